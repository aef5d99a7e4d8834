#include "study/provenance.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace wearlab::study {
namespace {

namespace fs = std::filesystem;

// a scratch folder for this file's tests
fs::path scratch_dir() {
  const fs::path dir = fs::path(WEARLAB_TEST_TMP) / "provenance";
  fs::create_directories(dir);
  return dir;
}

TEST(Sha256, EmptyMessageMatchesNistVector) {
  // FIPS 180-4 / NIST CSRC example: SHA-256("")
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, AbcMatchesNistVector) {
  // NIST example SHA256.pdf, one-block message "abc"
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlock448BitMessageMatchesNistVector) {
  // NIST example, the 448-bit message whose padding needs a second block
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, OneMillionAMatchesNistVector) {
  // NIST long-message vector: one million repetitions of 'a'
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaryLengthsMatchPythonHashlib) {
  // messages of n 'x' around the 55/56 and 64-byte padding edges, digests from
  // /usr/bin/python3 hashlib.sha256(b'x' * n).hexdigest()
  EXPECT_EQ(sha256_hex(std::string(55, 'x')),
            "d5e285683cd4efc02d021a5c62014694958901005d6f71e89e0989fac77e4072");
  EXPECT_EQ(sha256_hex(std::string(56, 'x')),
            "04c26261370ee7541549d16dee320c723e3fd14671e66a099afe0a377c16888e");
  EXPECT_EQ(sha256_hex(std::string(63, 'x')),
            "75220b47218278e656f2013bb8f0c455a25eaf01e86c64924e9d48d89776d6f2");
  EXPECT_EQ(sha256_hex(std::string(64, 'x')),
            "7ce100971f64e7001e8fe5a51973ecdfe1ced42befe7ee8d5fd6219506b5393c");
  EXPECT_EQ(sha256_hex(std::string(119, 'x')),
            "000b48d4edf0fa7bee3c6236ecd2785baa5db4eeb8bb54341b029e0d9fa5fb0c");
  EXPECT_EQ(sha256_hex(std::string(120, 'x')),
            "13f05a0b594787f5ecd315edc96141bd3243203d1b7d4f0836f37308b276ba98");
}

TEST(Sha256, FileDigestMatchesSha256sum) {
  // 100 text lines then the bytes 0..255 (4146 bytes); `sha256sum` of the same bytes gave
  // 1d6e5a43e44446da21595ba3d60cdaa00f40d36ae91017a7c756da3267c9178c
  std::string bytes;
  for (int i = 0; i < 100; ++i)
    bytes += "line " + std::to_string(i) + " of the wearlab provenance test\n";
  for (int b = 0; b < 256; ++b) bytes.push_back(static_cast<char>(b));
  ASSERT_EQ(bytes.size(), 4146u);
  const fs::path path = scratch_dir() / "sha256.bin";
  {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  }
  EXPECT_EQ(sha256_file_hex(path),
            "1d6e5a43e44446da21595ba3d60cdaa00f40d36ae91017a7c756da3267c9178c");
  EXPECT_EQ(file_digest(path).at("sha256"),
            "1d6e5a43e44446da21595ba3d60cdaa00f40d36ae91017a7c756da3267c9178c");
}

TEST(Sha256, MissingFileThrowsNamingIt) {
  // an unreadable file is an error naming the path; file_digest records it instead of throwing
  const fs::path path = scratch_dir() / "no_such_file";
  try {
    sha256_file_hex(path);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  const nlohmann::json digest = file_digest(path);
  EXPECT_FALSE(digest.contains("sha256"));
  EXPECT_NE(digest.at("error").get<std::string>().find(path.string()), std::string::npos);
}

TEST(Provenance, CpuModelIsTheFirstModelNameLine) {
  // the value after "model name\t:" of the first processor, trimmed; absent gives "unknown"
  const std::string cpuinfo =
      "processor\t: 0\nvendor_id\t: GenuineIntel\nmodel name\t: Intel(R) Xeon(R) CPU @ 2.20GHz\n\n"
      "processor\t: 1\nmodel name\t: Other CPU\n";
  EXPECT_EQ(cpu_model_from_cpuinfo(cpuinfo), "Intel(R) Xeon(R) CPU @ 2.20GHz");
  EXPECT_EQ(cpu_model_from_cpuinfo("processor\t: 0\nHardware\t: BCM2835\n"), "unknown");
}

TEST(Provenance, OsPrettyNameLosesItsQuotes) {
  // PRETTY_NAME="..." of /etc/os-release without the quotes; absent gives "unknown"
  const std::string os_release =
      "NAME=\"Debian GNU/Linux\"\nPRETTY_NAME=\"Debian GNU/Linux 12 "
      "(bookworm)\"\nVERSION_ID=\"12\"\n";
  EXPECT_EQ(pretty_name_from_os_release(os_release), "Debian GNU/Linux 12 (bookworm)");
  EXPECT_EQ(pretty_name_from_os_release("PRETTY_NAME=Alpine\n"), "Alpine");
  EXPECT_EQ(pretty_name_from_os_release("NAME=x\n"), "unknown");
}

TEST(Provenance, GitStateOfAFolderOutsideAnyRepositoryIsUnknown) {
  // /proc is never a git work tree: both fields unknown and the note says why
  const GitState state = git_state("/proc");
  EXPECT_EQ(state.commit, "unknown");
  EXPECT_FALSE(state.dirty.has_value());
  EXPECT_NE(state.note.find("/proc"), std::string::npos) << state.note;
}

TEST(Provenance, GitStateOfTheSourceTreeIsItsHeadCommit) {
  // the build's source tree: the commit is 40 hex digits and dirty is true or false
  // (skipped when the sources were built outside a git checkout or git is missing)
  const GitState state = git_state(build_source_dir());
  if (state.commit == "unknown") GTEST_SKIP() << state.note;
  EXPECT_EQ(state.commit.size(), 40u);
  EXPECT_EQ(state.commit.find_first_not_of("0123456789abcdef"), std::string::npos) << state.commit;
  EXPECT_TRUE(state.dirty.has_value());
  EXPECT_TRUE(state.note.empty()) << state.note;
}

TEST(Provenance, InputDigestsCoverTheSpecAndEveryFileItNames) {
  // the spec text's digest is SHA-256 of the text; files are keyed by role and unset ones left out
  const fs::path urdf = scratch_dir() / "robot.urdf";
  {
    std::ofstream out(urdf, std::ios::binary);
    out << "abc";
  }
  StudySpec spec;
  spec.source_text = "abc";
  spec.source_path = "spec.toml";
  spec.urdf = urdf;
  spec.servos = scratch_dir() / "missing_servos.toml";
  const nlohmann::json digests = input_digests(spec);
  const std::string abc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
  EXPECT_EQ(digests.at("spec").at("sha256"), abc);
  EXPECT_EQ(digests.at("urdf").at("sha256"), abc);
  EXPECT_TRUE(digests.at("servos").contains("error"));
  EXPECT_FALSE(digests.contains("params"));
  EXPECT_FALSE(digests.contains("deviation_reference"));
  EXPECT_FALSE(digests.contains("history_individuals"));
}

TEST(Provenance, LibraryVersionsNameEveryDependency) {
  // one non-empty version per library the study links, assimp's from its run-time API
  const nlohmann::json versions = library_versions();
  for (const char* name : {"bullet", "sundials", "eigen", "urdfdom", "urdfdom_headers", "assimp",
                           "tomlplusplus", "nlohmann_json", "cli11"}) {
    ASSERT_TRUE(versions.contains(name)) << name;
    EXPECT_FALSE(versions.at(name).get<std::string>().empty()) << name;
  }
  EXPECT_EQ(versions.at("eigen").get<std::string>().rfind("3.", 0), 0u);
  EXPECT_NE(versions.at("bullet").get<std::string>().find('.'), std::string::npos);
}

}  // namespace
}  // namespace wearlab::study
