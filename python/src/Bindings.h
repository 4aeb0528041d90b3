// The parts of the Python module jitstar._jitstar, one bind* function per file.
#pragma once

#include <pybind11/pybind11.h>

/** Robot, Scene and plan_in_memory (InMemory.cpp). */
void bindInMemory(pybind11::module_& m);
