#include "study/resume_provenance.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "study/provenance.h"

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

// a spec naming copies of the robot files in a folder of its own
StudySpec spec_in(const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path robot = fs::path(WEARLAB_DATA_DIR) / "robots/aibo_ers7";
  fs::copy_file(robot / "servos.toml", dir / "servos.toml");
  StudySpec spec;
  spec.source_text = "[[learner]]\nname = \"ga\"\n";
  spec.urdf = robot / "aibo_ers7.urdf";
  spec.servos = dir / "servos.toml";
  return spec;
}

// the digests are the files' SHA-256, and the same inputs and binary give no changes
TEST(ResumeProvenance, SameInputsGiveNoChanges) {
  const StudySpec spec = spec_in(fs::path(WEARLAB_TEST_TMP) / "resume_provenance" / "same");
  const auto a = resume_provenance(spec, "0.1.0", "abc", spec.urdf);
  EXPECT_EQ(a["inputs"]["servos"], sha256_file_hex(spec.servos));
  EXPECT_EQ(a["inputs"]["spec"], sha256_hex(spec.source_text));
  EXPECT_EQ(a["wearlab"]["executable_sha256"], sha256_file_hex(spec.urdf));
  EXPECT_TRUE(provenance_changes(a, resume_provenance(spec, "0.1.0", "abc", spec.urdf)).empty());
}

// an edited servo table, another version and a missing params file are each listed by name
TEST(ResumeProvenance, ListsEveryChangeByName) {
  StudySpec spec = spec_in(fs::path(WEARLAB_TEST_TMP) / "resume_provenance" / "changed");
  const auto before = resume_provenance(spec, "0.1.0", "abc", spec.urdf);
  const std::string old_digest = sha256_file_hex(spec.servos);
  std::ofstream(spec.servos, std::ios::app) << "# edited\n";
  const std::string new_digest = sha256_file_hex(spec.servos);
  spec.params = spec.servos.parent_path() / "missing.toml";
  const auto changes =
      provenance_changes(before, resume_provenance(spec, "0.2.0", "abc", spec.urdf));
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[0].rfind("inputs.params: (absent) → unreadable", 0), 0u) << changes[0];
  EXPECT_EQ(changes[1],
            "inputs.servos: " + old_digest.substr(0, 12) + " → " + new_digest.substr(0, 12));
  EXPECT_EQ(changes[2], "wearlab.version: 0.1.0 → 0.2.0");
}

}  // namespace
}  // namespace wearlab::study
