// The one atomic-write helper (#15 item 4): temporaries are created with O_EXCL | O_NOFOLLOW
// under unpredictable names, so a symlink planted at the old predictable name is never
// followed; every writer (presets, images, EXR layers, manifests) goes through it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "render/core/atomic_file.h"
#include "tests/test_files.h"
#include "render/core/exr_writer.h"
#include "render/core/image.h"
#include "render/core/preset.h"

namespace fs = std::filesystem;
using namespace eyetooth;
using eyetooth::testing::thrown;

namespace {
// This file's temporary folders (tests/test_files.h).
struct TempDir : eyetooth::testing::TempDir {
  TempDir() : eyetooth::testing::TempDir("atomic") {}
};
}  // namespace

namespace {

std::string contents(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

int entries(const fs::path& dir) {
  int n = 0;
  for (auto& e : fs::directory_iterator(dir)) n += e.path().filename().string()[0] == '.';
  return n;
}

}  // namespace

TEST(AtomicFile, APlantedSymlinkAtThePredictableNameIsNeverFollowed) {
  TempDir t;
  const std::string victim = t / "victim";
  std::ofstream(victim) << "precious";
  fs::create_directories(t.dir / "out");
  // `ln -s victim out/.o.png.tmp$$` made `render --out out/o.png` overwrite the victim.
  const std::string pid = std::to_string(::getpid());
  for (const char* name : {"o.png", "o.exr", "p.json"})
    fs::create_symlink(victim, t.dir / "out" / ("." + std::string(name) + ".tmp" + pid));
  Image img(4, 2, 4);
  for (float& x : img.pixels) x = 0.5f;
  writeImage(t / "out/o.png", img);
  writeExrLayers(t / "out/o.exr", {{"", &img, {"R", "G", "B", "A"}, {0, 1, 2, 3}, false}});
  savePresetFile(t / "out/p.json", Look());
  EXPECT_EQ(contents(victim), "precious");
  EXPECT_EQ(readImage(t / "out/o.png").width, 4);
  EXPECT_EQ(readImage(t / "out/o.exr").pixels[0], 0.5f);
  Look back;
  loadPresetFile(t / "out/p.json", back);
  EXPECT_EQ(back, Look());
  EXPECT_EQ(entries(t.dir / "out"), 3) << "only the three planted links remain hidden";
}

TEST(AtomicFile, ATargetThatIsASymlinkIsReplacedNotFollowed) {
  TempDir t;
  const std::string victim = t / "victim";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, t.dir / "link.json");
  writeFileAtomically(t / "link.json", "new");
  EXPECT_EQ(contents(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(t.dir / "link.json"));
  EXPECT_EQ(contents(t / "link.json"), "new");
}

TEST(AtomicFile, TemporaryIsANewRegularFileRemovedWithoutCommit) {
  TempDir t;
  std::string tmp;
  {
    AtomicFile f(t / "a.bin");
    tmp = f.temporaryPath();
    struct stat st {};
    ASSERT_EQ(::lstat(tmp.c_str(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode));
    EXPECT_EQ(fs::path(tmp).parent_path(), t.dir) << "in the target's folder: rename stays atomic";
    AtomicFile g(t / "a.bin");
    EXPECT_NE(g.temporaryPath(), tmp) << "names are not reused, even within one process";
    f.write("abc", 3);
  }
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_FALSE(fs::exists(t / "a.bin"));
  {
    AtomicFile f(t / "a.bin");
    f.write("abc", 3);
    f.commit();
  }
  EXPECT_EQ(contents(t / "a.bin"), "abc");
  EXPECT_EQ(entries(t.dir), 0) << "no temporary left";
}

TEST(AtomicFile, StaleTemporariesAreRecognisedInBothForms) {
  long pid = 0;
  EXPECT_TRUE(isAtomicTemporaryOf(".f_0001.exr.tmp123.ab12cd", {"f_0001.exr"}, pid));
  EXPECT_EQ(pid, 123);
  EXPECT_TRUE(isAtomicTemporaryOf(".f_0001.exr.tmp77", {"f_0001.exr"}, pid));
  EXPECT_EQ(pid, 77);
  EXPECT_TRUE(isAtomicTemporaryOf(".a.tmp5.tmp9.tmpabc", {"a.tmp5"}, pid)) << "a suffix that looks like .tmp";
  EXPECT_EQ(pid, 9);
  EXPECT_FALSE(isAtomicTemporaryOf(".f_0002.exr.tmp123.ab12cd", {"f_0001.exr"}, pid));
  EXPECT_FALSE(isAtomicTemporaryOf("f_0001.exr.tmp123", {"f_0001.exr"}, pid));
  EXPECT_FALSE(isAtomicTemporaryOf(".f_0001.exr.tmpx", {"f_0001.exr"}, pid));
  TempDir t;
  // pid 999999999 is above Linux's pid_max (2^22): its writer is certainly dead.
  std::ofstream(t / ".f.exr.tmp999999999.zz9abc") << "x";
  std::ofstream(t / (".f.exr.tmp" + std::to_string(::getpid()) + ".zz9abc")) << "x";  // ours: live
  EXPECT_EQ(removeStaleTemporaries(t.dir.string(), {"f.exr"}), 1);
  EXPECT_EQ(entries(t.dir), 1);
}
