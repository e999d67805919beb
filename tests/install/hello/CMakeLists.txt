# An out-of-tree skill plugin, built against an installed Libero (tests/install/check_install.cmake).
cmake_minimum_required(VERSION 3.25)
project(hello_plugin LANGUAGES CXX)
find_package(libero REQUIRED)
libero_add_plugin(hello hello.cpp)
