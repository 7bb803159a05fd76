#pragma once
namespace fvp {
/// Register every model of libfvp (kernels, gradient forms, PPE sources, linear solvers, the
/// fvpFlow solver module, its function objects). Idempotent.
void registerFvpModels();
} // namespace fvp
