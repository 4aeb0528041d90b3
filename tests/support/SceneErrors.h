// Test helper: a call that must throw SceneError with a message naming the fault.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <utility>

#include "jitstar/Scene.h"

namespace jitstar::testing {

/** Expects f() to throw SceneError whose message contains every part. */
template <typename F>
void expectSceneError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected SceneError mentioning '" << *parts.begin() << "'";
  } catch (const SceneError& e) {
    for (const auto& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

/** The same for one part. */
template <typename F>
void expectSceneError(F&& f, const std::string& part) {
  expectSceneError(std::forward<F>(f), {part});
}

}  // namespace jitstar::testing
