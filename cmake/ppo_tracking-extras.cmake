# Included by downstream packages' find_package(catkin COMPONENTS ppo_tracking):
# the core's headers include Eigen and Ceres.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
list(APPEND ppo_tracking_LIBRARIES Eigen3::Eigen Ceres::ceres)
