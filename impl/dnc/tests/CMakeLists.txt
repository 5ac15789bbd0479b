circumspect_add_test(impl_dnc_tests impl SOURCES dnc_test.cpp DEPS circumspect::impl_dnc circumspect::fuzz)
