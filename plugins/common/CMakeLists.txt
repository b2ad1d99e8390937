# Helpers shared by the algorithm plugins (never by core, widgets or app).
add_library(lb_plugin_common STATIC pcl_cloud.cpp plugin_util.cpp geometry.cpp adaptive_ransac.cpp)
target_include_directories(lb_plugin_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lb_plugin_common PUBLIC lidarbench_core pcl_common Eigen3::Eigen PRIVATE lb_warnings)
target_include_directories(lb_plugin_common SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
lb_system_includes(lb_plugin_common Eigen3::Eigen)
set_target_properties(lb_plugin_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
