add_library(ecosim_policy STATIC policy.cpp level0_policy.cpp tabular_policy.cpp policy_file.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(ecosim_policy PUBLIC ecosim_driving PRIVATE ZLIB::ZLIB)
ecosim_warnings(ecosim_policy)
