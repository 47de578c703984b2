// The translation unit that builds the Qt precompiled header every slamr_add_qtest target reuses
// (cmake/SlamrTesting.cmake); it has no code of its own.
