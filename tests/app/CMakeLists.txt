iat_add_tests(app
  SOURCES main_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_tests iamatree)
