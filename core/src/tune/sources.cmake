# tune/: parameter sweeps (threshold tuning) on top of the plugin runner and the evaluator.
set(LB_TUNE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/stage_cache.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_frames.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_rows.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_output.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_merge.cpp)
list(APPEND LB_CORE_SOURCES ${LB_TUNE_SOURCES})
if(TARGET TBB::tbb)
  set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/stage_cache.cpp ${CMAKE_CURRENT_LIST_DIR}/sweep_runner.cpp
                              PROPERTIES COMPILE_DEFINITIONS LB_HAVE_TBB=1)
endif()
