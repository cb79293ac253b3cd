# The one episode loop, over the Traffic interface (SumoTraffic in runs, FakeTraffic in tests),
# and the sink interface it reports to.
add_library(ecosim_episode STATIC episode_loop.cpp episode_sink.cpp ego_env.cpp collision_anatomy.cpp)
target_link_libraries(ecosim_episode PUBLIC ecosim_plan)
ecosim_warnings(ecosim_episode)
ecosim_layer(ecosim_episode episode)
