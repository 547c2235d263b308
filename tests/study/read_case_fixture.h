#pragma once
/// \file Test fixture for study::read_case: writes a case text into a per-test temporary
/// directory and returns the InputError message of reading it and of the checks `tmdfe
/// check` makes before assembling (mesh_case, load_measurements).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"
#include "study/analyses/run_measure.h"
#include "study/build/build_model.h"
#include "study/case/case.h"

namespace tmdfe::study::test {

namespace fs = std::filesystem;

/// Each test writes its case into its own directory under the GoogleTest temp dir.
class ReadCase : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("tmdfe_read_case_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text, const std::string& name = "case.yaml") const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  /// The InputError message read_case, mesh_case or load_measurements gives for `text` (""
  /// and a test failure if none).
  std::string error_of(const std::string& text) const {
    try {
      const Case c = read_case(write(text));
      mesh_case(c);
      load_measurements(c);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "read_case accepted:\n" << text;
    return "";
  }

  fs::path dir_;
};

// A valid base, one line per top-level key; error tests replace or add lines.
inline const std::string kMaterials = "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}\n";
inline const std::string kSections = "sections: {bar: {shape: rectangle, b: 0.01, h: 0.02}}\n";
inline const std::string kNodes = "nodes: {A: [0, 0, 0], B: [1, 0, 0], C: [0, 1, 0]}\n";
inline const std::string kAnalyses = "analyses: [{type: modal, modes: 4}]\n";
inline const std::string kBase = kMaterials + kSections + kNodes + kAnalyses;  // lines 1-4
inline const std::string kBody =                                               // line 5
    "bodies: {pump: {mass: 65, cg: [1, 0, 0.3], inertia: [1, 1, 1], "
    "points: {m1: [0.9, 0, 0], m2: [1.1, 0, 0]}}}\n";

}  // namespace tmdfe::study::test
