// firmware/inject_on.cpp — the negative-control image: suite.cpp flips one bit of one run-time
// result, which the suite must report as exactly one mismatch (exit status 1).
extern "C" {
extern const bool rotkit_fw_inject_mismatch;
const bool rotkit_fw_inject_mismatch = true;
}
