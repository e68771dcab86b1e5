# The paper's robot (section 4.3, table 1): DH kinematics, task-space paths and their rough
# interpolation into joint positions, the paper's cases. Eigen only.
file(GLOB MRTSLTP_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
mrtsltp_library(robot ${MRTSLTP_ROBOT_SOURCES})
target_link_libraries(mrtsltp_robot PUBLIC mrtsltp::planner)
