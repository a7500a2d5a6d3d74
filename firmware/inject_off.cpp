// firmware/inject_off.cpp — the normal suite image: no injected mismatch (see suite.cpp).
extern "C" {
extern const bool rotkit_fw_inject_mismatch;
const bool rotkit_fw_inject_mismatch = false;
}
