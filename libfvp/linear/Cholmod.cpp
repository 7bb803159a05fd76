#include "libfvp/linear/Cholmod.hpp"

#include "libcore/error/Error.hpp"

#include <Eigen/CholmodSupport>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <vector>

namespace fvp::linearSolvers {

namespace {

/// Eigen's supernodal LL^T with access to CHOLMOD's factor (failed column, permutation), and
/// its analyzePattern and factorize on a view of the arrays (Eigen's take a SparseMatrix): the
/// same CHOLMOD calls on the same cholmod_sparse (Eigen's viewAsCholmod of the lower triangle).
class SupernodalLlt final : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
public:
    cholmod_factor* factor() const { return this->m_cholmodFactor; }

    void analyzeView(const SparseMatrixView& A) {
        if (this->m_cholmodFactor) {
            cholmod_free_factor(&this->m_cholmodFactor, &this->cholmod());
            this->m_cholmodFactor = nullptr;
        }
        cholmod_sparse a = lowerView(A);
        this->m_cholmodFactor = cholmod_analyze(&a, &this->cholmod());
        this->m_isInitialized = true;
        this->m_info = Eigen::Success;
        this->m_analysisIsOk = true;
        this->m_factorizationIsOk = false;
    }

    void factorizeView(const SparseMatrixView& A) {
        cholmod_sparse a = lowerView(A);
        cholmod_factorize_p(&a, this->m_shiftOffset, nullptr, 0, this->m_cholmodFactor,
                            &this->cholmod());
        this->m_info = this->m_cholmodFactor->minor == this->m_cholmodFactor->n
                           ? Eigen::Success
                           : Eigen::NumericalIssue;
        this->m_factorizationIsOk = true;
    }

private:
    static cholmod_sparse lowerView(const SparseMatrixView& A) {
        static_assert(std::is_same_v<SparseMatrix::StorageIndex, int>, "CHOLMOD_INT indices");
        cholmod_sparse a;
        std::memset(&a, 0, sizeof(a));
        a.nrow = static_cast<std::size_t>(A.rows());
        a.ncol = static_cast<std::size_t>(A.cols());
        a.nzmax = static_cast<std::size_t>(A.nonZeros());
        a.p = const_cast<int*>(A.outerIndexPtr()); // read only
        a.i = const_cast<int*>(A.innerIndexPtr());
        a.x = const_cast<double*>(A.valuePtr());
        a.z = nullptr;
        a.sorted = 1;
        a.packed = 1;
        a.nz = nullptr;
        a.stype = -1; // the lower triangle
        a.itype = CHOLMOD_INT;
        a.xtype = CHOLMOD_REAL;
        a.dtype = CHOLMOD_DOUBLE;
        return a;
    }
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
    std::vector<double> r;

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

    bool samePattern(const SparseMatrixView& A) const {
        const auto n = static_cast<std::size_t>(A.outerSize());
        if (!analysed || outer.size() != n + 1)
            return false;
        const auto nnz = static_cast<std::size_t>(A.nonZeros());
        return inner.size() == nnz && std::equal(outer.begin(), outer.end(), A.outerIndexPtr()) &&
               std::equal(inner.begin(), inner.end(), A.innerIndexPtr());
    }
    void keepPattern(const SparseMatrixView& A) {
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

void Cholmod::doSetMatrix(const SparseMatrixView& A) {
    A_.reset();
    impl_->factored = false;
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    if (A.rows() > 0) {
        if (!impl_->samePattern(A)) {
            impl_->analysed = false;
            impl_->llt.analyzeView(A);
            FVP_CHECK(impl_->llt.factor() != nullptr && impl_->llt.cholmod().status >= CHOLMOD_OK,
                      InternalError(fmt::format("CHOLMOD analysis failed (status {})",
                                                impl_->llt.cholmod().status),
                                    fmt::format("linear solver '{}'", name()),
                                    "out of memory, or a malformed matrix"));
            impl_->keepPattern(A);
            impl_->analysed = true;
            ++analyses_;
        }
        impl_->llt.factorizeView(A);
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
    A_.emplace(A);
}

LinearSolveReport Cholmod::doSolve(const VectorView& b, MutableVectorView x) {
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
    report.residual =
        linear::residual(*A_, b, x, linear::mapResized(impl_->r, static_cast<std::size_t>(n))) /
        bNorm;
    report.converged = report.residual <= controls_.tolerance;
    return report;
}

} // namespace fvp::linearSolvers
