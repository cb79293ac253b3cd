# Policies and drivers: the Policy interface (level-0, random, constant, tabular), policy files,
# the FSM controller, and Driver, behind which every vehicle (and the ego) decides its command.
add_library(ecosim_policy STATIC policy.cpp level0_policy.cpp tabular_policy.cpp policy_file.cpp driver.cpp return_to_lane_driver.cpp
                          fsm_controller.cpp)
target_link_libraries(ecosim_policy PUBLIC ecosim_driving)
ecosim_warnings(ecosim_policy)
ecosim_layer(ecosim_policy policy)
