# What a driver sees and does: observations, actions and masks, collisions, the reward. Pure
# functions over traffic states; no SUMO.
add_library(ecosim_driving STATIC actions.cpp neighbours.cpp observation.cpp collisions.cpp
            problem_scenarios.cpp reward.cpp)
target_link_libraries(ecosim_driving PUBLIC ecosim_traffic)
ecosim_warnings(ecosim_driving)
ecosim_layer(ecosim_driving driving)
