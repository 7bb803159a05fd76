#include "libfvp/linear/Cholmod.hpp"

#include "libcore/error/Error.hpp"

#include <Eigen/CholmodSupport>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace fvp::linearSolvers {

namespace {

/// Eigen's supernodal LL^T with access to CHOLMOD's factor (failed column, permutation).
class SupernodalLlt final : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
public:
    cholmod_factor* factor() const { return this->m_cholmodFactor; }
};

} // namespace

struct Cholmod::Impl {
    SupernodalLlt llt;
    bool analysed = false;
    bool factored = false;
    std::vector<SparseMatrix::StorageIndex> outer, inner; ///< pattern of the analysis
    cholmod_dense* X = nullptr;                           ///< solution, reused
    cholmod_dense* Y = nullptr;                           ///< workspace, reused
    cholmod_dense* E = nullptr;                           ///< workspace, reused
    DenseVector r;

    Impl() {
        llt.cholmod().print = 0; // errors are reported by us, not printed by CHOLMOD
    }
    ~Impl() {
        cholmod_common& c = llt.cholmod();
        for (cholmod_dense** d : {&X, &Y, &E})
            if (*d)
                cholmod_free_dense(d, &c);
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    bool samePattern(const SparseMatrix& A) const {
        const auto n = static_cast<std::size_t>(A.outerSize());
        if (!analysed || outer.size() != n + 1)
            return false;
        const auto nnz = static_cast<std::size_t>(A.nonZeros());
        return inner.size() == nnz && std::equal(outer.begin(), outer.end(), A.outerIndexPtr()) &&
               std::equal(inner.begin(), inner.end(), A.innerIndexPtr());
    }
    void keepPattern(const SparseMatrix& A) {
        outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
        inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    }
};

ParameterSchema Cholmod::schema() {
    return linear::SolverControls::schema("direct sparse Cholesky (SuiteSparse CHOLMOD)", false);
}

std::string Cholmod::description() {
    return "direct sparse Cholesky factorisation by SuiteSparse CHOLMOD (supernodal LL^T)";
}

Cholmod::Cholmod(const ModelChoice& choice)
    : LinearSolver(choice), controls_(linear::SolverControls::read(choice, false)),
      impl_(std::make_unique<Impl>()) {}

Cholmod::~Cholmod() = default;

void Cholmod::setMatrix(const SparseMatrix& A) {
    A_ = nullptr;
    impl_->factored = false;
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    if (A.rows() > 0) {
        if (!impl_->samePattern(A)) {
            impl_->analysed = false;
            impl_->llt.analyzePattern(A);
            FVP_CHECK(impl_->llt.factor() != nullptr && impl_->llt.cholmod().status >= CHOLMOD_OK,
                      InternalError(fmt::format("CHOLMOD analysis failed (status {})",
                                                impl_->llt.cholmod().status),
                                    fmt::format("linear solver '{}'", name()),
                                    "out of memory, or a malformed matrix"));
            impl_->keepPattern(A);
            impl_->analysed = true;
            ++analyses_;
        }
        impl_->llt.factorize(A);
        if (impl_->llt.info() != Eigen::Success) {
            const cholmod_factor* L = impl_->llt.factor();
            long row = -1;
            if (L != nullptr && L->minor < L->n)
                row = L->Perm != nullptr ? static_cast<const int*>(L->Perm)[L->minor]
                                         : static_cast<long>(L->minor);
            impl_->analysed = false; // a failed factor is not reused
            linear::throwNotPositiveDefinite(
                name(), row,
                fmt::format("the Cholesky factorisation broke down at pivot {} of {} (CHOLMOD "
                            "status {})",
                            L ? static_cast<long>(L->minor) : -1L, A.rows(),
                            impl_->llt.cholmod().status));
        }
    }
    impl_->factored = true;
    countSetup();
    A_ = &A;
}

LinearSolveReport Cholmod::solve(const DenseVector& b, DenseVector& x) {
    linear::prepareSolve(A_, b, x, name());
    LinearSolveReport report;
    double bNorm = 0.0;
    if (linear::trivialSolve(b, x, report, bNorm))
        return report;
    const Eigen::Index n = b.size();
    cholmod_common& c = impl_->llt.cholmod();
    cholmod_dense B;
    std::memset(&B, 0, sizeof(B));
    B.nrow = static_cast<std::size_t>(n);
    B.ncol = 1;
    B.nzmax = static_cast<std::size_t>(n);
    B.d = static_cast<std::size_t>(n);
    B.x = const_cast<double*>(b.data()); // read only
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    const int ok = cholmod_solve2(CHOLMOD_A, impl_->llt.factor(), &B, nullptr, &impl_->X, nullptr,
                                  &impl_->Y, &impl_->E, &c);
    FVP_CHECK(ok != 0 && impl_->X != nullptr,
              InternalError(fmt::format("CHOLMOD solve failed (status {})", c.status),
                            fmt::format("linear solver '{}'", name()), "out of memory?"));
    std::memcpy(x.data(), impl_->X->x, static_cast<std::size_t>(n) * sizeof(double));
    report.residual = linear::residual(*A_, b, x, impl_->r) / bNorm;
    report.converged = report.residual <= controls_.tolerance;
    return report;
}

} // namespace fvp::linearSolvers
