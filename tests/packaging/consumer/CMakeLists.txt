# A program that uses installed GraspHTK through find_package, as a user's
# project would (tests/packaging/test_install.cpp builds it).
cmake_minimum_required(VERSION 3.16)
project(GraspHTKConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(GraspHTK 0.1 REQUIRED)
add_executable(count_models count_models.cpp)
target_link_libraries(count_models PRIVATE GraspHTK::mmf)
