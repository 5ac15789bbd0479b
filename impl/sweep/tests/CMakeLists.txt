circumspect_add_test(impl_sweep_tests impl SOURCES sweep_test.cpp DEPS circumspect::impl_sweep circumspect::fuzz)
