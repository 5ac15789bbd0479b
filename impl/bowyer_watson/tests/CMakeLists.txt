circumspect_add_test(impl_bowyer_watson_tests impl SOURCES bowyer_watson_test.cpp DEPS circumspect::impl_bowyer_watson circumspect::fuzz)
