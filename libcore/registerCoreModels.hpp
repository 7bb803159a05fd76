#pragma once
namespace fvp {
/// Register every model of libcore (function objects, ...). Idempotent.
void registerCoreModels();
} // namespace fvp
