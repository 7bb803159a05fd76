#pragma once
namespace fvp {
/// Register every model of libcoupling. Idempotent.
void registerCouplingModels();
/// Register the models of all four libraries (what every application calls first).
void registerAllModels();
} // namespace fvp
