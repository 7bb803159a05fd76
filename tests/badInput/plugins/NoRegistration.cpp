// A shared library that is not an OpenFVP plugin: it exports no `openfvpRegisterPlugin`.
// Loading it through `libs:` must be an input error that says how to fix the plugin.
extern "C" __attribute__((visibility("default"))) int openfvpBadInputNotAPlugin() {
    return 42;
}
