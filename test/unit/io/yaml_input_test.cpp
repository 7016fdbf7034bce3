// What yaml-cpp under ConfigSection makes of unusual files: each either reads
// as YAML means it or is an error naming file, line and column.
#include <gtest/gtest.h>

#include "../temporary_directory.hpp"
#include "ppo_tracking/io/config_section.hpp"

namespace ppo_tracking {
namespace {

std::string errorOf(const std::string& path) {
  try {
    ConfigSection::openFile(path);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(YamlInput, ByteOrderMarkIsSkipped) {
  TemporaryDirectory dir;
  ConfigSection root =
      ConfigSection::openFile(dir.write("bom.yaml", "\xEF\xBB\xBFspeed: 209.5\nname: x\n"));
  EXPECT_EQ(root.number("speed", Range::any()), 209.5);
  EXPECT_EQ(root.text("name"), "x");
  root.finish();
}

TEST(YamlInput, NulByteIsAnErrorWithItsPositionAndTheWholeMessage) {
  TemporaryDirectory dir;
  const std::string path = dir.write("nul.yaml", std::string("a: 1\nb: x\0y\nc: 2\n", 17));
  const std::string message = errorOf(path);
  EXPECT_EQ(message, path + ":2:5: NUL byte: a config file must be text");
}

TEST(YamlInput, DirectoryIsNamedAsSuch) {
  TemporaryDirectory dir;
  std::filesystem::create_directory(dir.path("plant.yaml"));
  EXPECT_EQ(errorOf(dir.path("plant.yaml")),
            dir.path("plant.yaml") + ": is a directory, not a file");
}

TEST(YamlInput, MissingFileGivesTheReason) {
  EXPECT_EQ(errorOf("/nonexistent/plant.yaml"),
            "/nonexistent/plant.yaml: cannot open file (No such file or directory)");
}

TEST(YamlInput, ApostropheInAPlainValueIsPartOfIt) {
  TemporaryDirectory dir;
  ConfigSection root = ConfigSection::openFile(dir.write("a.yaml", "label: driver's profile\n"));
  EXPECT_EQ(root.text("label"), "driver's profile");
}

TEST(YamlInput, CommaInsideAQuotedFlowItemStaysInTheItem) {
  TemporaryDirectory dir;
  ConfigSection root =
      ConfigSection::openFile(dir.write("q.yaml", "sizes: [\"1,5\", 2]\nhorizons: [1, 2]\n"));
  EXPECT_EQ(root.integers("horizons", 0, 10), (std::vector<int>{1, 2}));
  try {
    root.numbers("sizes", Range::any());
    FAIL() << "read '1,5' as a number";
  } catch (const ConfigError& error) {
    EXPECT_NE(
        std::string(error.what()).find("q.yaml:1:9: sizes: expected a finite number, got '1,5'"),
        std::string::npos)
        << error.what();
  }
}

TEST(YamlInput, DuplicateKeyIsAnErrorAtTheSecondOne) {
  TemporaryDirectory dir;
  const std::string path = dir.write("d.yaml", "plant:\n  a: 1\n  a: 2\n");
  EXPECT_EQ(errorOf(path), path + ":3:3: duplicate key 'a'");
}

TEST(YamlInput, SyntaxErrorNamesLineAndColumn) {
  TemporaryDirectory dir;
  const std::string path = dir.write("s.yaml", "a: 1\nb: [1, 2\n");
  EXPECT_NE(errorOf(path).find(path + ":3:1: "), std::string::npos) << errorOf(path);
}

TEST(YamlInput, EmptyDocumentIsNamed) {
  TemporaryDirectory dir;
  const std::string path = dir.write("e.yaml", "# nothing\n");
  EXPECT_EQ(errorOf(path), path + ":1:1: document: expected a mapping, got an empty document");
}

TEST(YamlInput, KeyWithoutValueSaysSo) {
  TemporaryDirectory dir;
  ConfigSection root = ConfigSection::openFile(dir.write("k.yaml", "a:\nb: 1\n"));
  try {
    root.number("a", Range::any());
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("k.yaml:1:1: a: expected a scalar, got nothing"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace ppo_tracking
