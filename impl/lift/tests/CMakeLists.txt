circumspect_add_test(impl_lift_tests impl SOURCES lift_test.cpp DEPS circumspect::impl_lift circumspect::fuzz)
