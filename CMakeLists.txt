cmake_minimum_required(VERSION 3.0.2)
project(osmag_copilot)

# Debian's ROS packages ship CMake configs only for rospy, std_msgs, geometry_msgs,
# actionlib_msgs and the generators; the other run-time dependencies (actionlib, nav_msgs, ...) are Python-only
# there and are declared in package.xml. Their .msg files are found under /usr/share.
find_package(catkin REQUIRED COMPONENTS rospy std_msgs geometry_msgs actionlib_msgs
  message_generation)
foreach(_dep nav_msgs sensor_msgs)
  if(NOT ${_dep}_FOUND AND EXISTS /usr/share/${_dep}/msg)
    set(${_dep}_MSG_INCLUDE_DIRS /usr/share/${_dep}/msg)
  endif()
endforeach()

catkin_python_setup()

# Interfaces are generated for whatever msg/, srv/ and action/ hold.
file(GLOB _msgs RELATIVE ${PROJECT_SOURCE_DIR}/msg ${PROJECT_SOURCE_DIR}/msg/*.msg)
file(GLOB _srvs RELATIVE ${PROJECT_SOURCE_DIR}/srv ${PROJECT_SOURCE_DIR}/srv/*.srv)
file(GLOB _actions RELATIVE ${PROJECT_SOURCE_DIR}/action ${PROJECT_SOURCE_DIR}/action/*.action)
if(_msgs)
  add_message_files(FILES ${_msgs})
endif()
if(_srvs)
  add_service_files(FILES ${_srvs})
endif()
if(_actions)
  add_action_files(FILES ${_actions})
endif()
if(_msgs OR _srvs OR _actions)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs actionlib_msgs)
endif()

catkin_package(CATKIN_DEPENDS rospy std_msgs geometry_msgs actionlib_msgs message_runtime)

file(GLOB _nodes ${PROJECT_SOURCE_DIR}/scripts/*)
if(_nodes)
  catkin_install_python(PROGRAMS ${_nodes}
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(DIRECTORY launch maps prompts config
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # rostest has no CMake config in Debian; `make test` (README) runs test/*.test with the
  # rostest command instead. Where it exists (a ROS distribution), hook the suites in.
  find_package(rostest QUIET)
  if(rostest_FOUND)
    file(GLOB _rostests ${PROJECT_SOURCE_DIR}/test/*.test)
    foreach(_t ${_rostests})
      add_rostest(${_t})
    endforeach()
  endif()
endif()
