// tests/flag_matrix/m4f_main.cpp — the Cortex-M4F entry point of the flag-matrix image: firmware's
// startup code (firmware/startup.cpp) calls rotkit_fw_main, whose status QEMU reports by
// semihosting (tools/flag_matrix.sh).
extern "C" int rotkit_flag_matrix_main();
extern "C" int rotkit_fw_main() { return rotkit_flag_matrix_main(); }
