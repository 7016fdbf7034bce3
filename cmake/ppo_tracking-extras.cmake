# Included by downstream packages' find_package(catkin COMPONENTS ppo_tracking):
# the core's headers include Eigen and Ceres. yaml-cpp and nlohmann-json are
# private to the core (no installed header includes them): a downstream
# package needs neither.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
list(APPEND ppo_tracking_LIBRARIES Eigen3::Eigen Ceres::ceres)
