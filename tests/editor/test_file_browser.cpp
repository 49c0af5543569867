// The file browser's listing (app/editor/file_browser.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/editor/editor_actions.h"
#include "app/editor/file_browser.h"

using namespace eyetooth::editor;
namespace fs = std::filesystem;

TEST(FileBrowser, ListsDirectoriesFirstThenMatchingFilesSorted) {
  const fs::path d = fs::path(EYETOOTH_TEST_OUTPUT_DIR) / "editor-browser";
  fs::remove_all(d);
  fs::create_directories(d / "zdir");
  fs::create_directories(d / "Adir");
  fs::create_directories(d / ".hidden");
  for (const char* f : {"b.json", "A.JSON", "c.txt", ".x.json"}) std::ofstream(d / f) << "{}";
  std::string err;
  const auto e = listDirectory(d.string(), {".json"}, err);
  EXPECT_EQ(err, "");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].name, "Adir");
  EXPECT_TRUE(e[0].isDir);
  EXPECT_EQ(e[1].name, "zdir");
  EXPECT_EQ(e[2].name, "A.JSON");
  EXPECT_EQ(e[3].name, "b.json");
  EXPECT_EQ(listDirectory(d.string(), {}, err).size(), 5u);
  EXPECT_TRUE(listDirectory((d / "missing").string(), {}, err).empty());
  EXPECT_NE(err, "");
}

TEST(FileBrowser, ExtensionsAreCaseInsensitive) {
  EXPECT_TRUE(hasExtension("/a/b/Look.JSON", {".json"}));
  EXPECT_TRUE(hasExtension("x.exr", {".png", ".exr"}));
  EXPECT_FALSE(hasExtension("x.json.bak", {".json"}));
  EXPECT_FALSE(hasExtension("json", {".json"}));
}

TEST(FileBrowser, PresetDirectoriesIncludeTheSourceTreeOnce) {
  EditorState s;
  s.sourceDir = EYETOOTH_SOURCE_DIR;
  const auto dirs = presetDirectories(s);
  ASSERT_EQ(dirs.size(), 1u);
  EXPECT_EQ(fs::path(dirs[0]).filename(), "presets");
  s.doc.open(std::string(EYETOOTH_SOURCE_DIR) + "/presets/default.json");
  EXPECT_EQ(presetDirectories(s).size(), 1u) << "the current preset's directory is the same one";
}
