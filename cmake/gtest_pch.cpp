// The translation unit that builds the GoogleTest precompiled header every slamr_add_gtest target reuses
// (cmake/SlamrTesting.cmake); it has no code of its own.
