# An application that embeds radreg from its installed package:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<radreg's install prefix>
#   cmake --build build-embed && build-embed/embed
cmake_minimum_required(VERSION 3.25)
project(radreg_embed_example LANGUAGES CXX)
find_package(radreg 0.1 REQUIRED COMPONENTS pipeline)
add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE radreg::pipeline)
target_compile_features(embed PRIVATE cxx_std_20)
