# A host project that uses an installed pidail the documented way.
cmake_minimum_required(VERSION 3.25)
project(pidail_consumer LANGUAGES C)
find_package(pidail 0.2 CONFIG REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE pidail::pidail)
