#pragma once
namespace fvp {
/// Register every model of libdem (contact laws, walls, the demFlow solver module, its function
/// objects). Idempotent.
void registerDemModels();
} // namespace fvp
