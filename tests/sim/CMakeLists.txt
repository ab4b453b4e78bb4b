fingergait_add_test(sundials_test.cpp LIBS fingergait::sim)
fingergait_add_test(clearance_test.cpp LIBS fingergait::sim)
