fingergait_add_test(contact_equations_test.cpp LIBS fingergait::contact)
