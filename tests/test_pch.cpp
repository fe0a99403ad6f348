// The target that owns the test executables' precompiled header (tests/test_pch.h);
// it compiles nothing else (an empty gtest program, never run).
