// The targets that compile the precompiled test headers (mensura_test_headers() in
// tests/CMakeLists.txt), one per folder, for its tests without a window to reuse.
int main() { return 0; }
