# ROS 2 bags: CDR, rosbag2 sqlite3 and MCAP storage, the bag source.
list(APPEND LB_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cdr.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_messages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bag_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rosbag2_sqlite.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mcap_format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mcap_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mcap_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capture_to_mcap.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bag_source.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LB_SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)
pkg_check_modules(LB_ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)
pkg_check_modules(LB_LZ4 REQUIRED IMPORTED_TARGET GLOBAL liblz4)
list(APPEND LB_CORE_PRIVATE_LIBS PkgConfig::LB_SQLITE3 PkgConfig::LB_ZSTD PkgConfig::LB_LZ4)
