list(APPEND LB_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/timing_stats.cpp
  ${CMAKE_CURRENT_LIST_DIR}/point_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_matcher.cpp
  ${CMAKE_CURRENT_LIST_DIR}/roi.cpp
  ${CMAKE_CURRENT_LIST_DIR}/channel_region.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sensor_models.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/eval_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/eval_report.cpp)
