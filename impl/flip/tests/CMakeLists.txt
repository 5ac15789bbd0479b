circumspect_add_test(impl_flip_tests impl SOURCES flip_test.cpp DEPS circumspect::impl_flip circumspect::fuzz)
