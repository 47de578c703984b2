#include "core/io/file_sink.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/file_read.h"
#include "core/io/testing/test_files.h"

namespace slamr {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::size_t filesIn(const std::string& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFileSink, FileAppearsOnlyOnClose) {
  TempDir dir;
  const std::string path = dir.file("map.pgm");
  auto sink = AtomicFileSink::open(path);
  ASSERT_TRUE(sink) << sink.error().message;
  ASSERT_TRUE((*sink)->write("hello "));
  ASSERT_TRUE((*sink)->write("world"));
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE((*sink)->close());
  EXPECT_EQ(readFileBytes(path, 100).value(), "hello world");
  EXPECT_EQ(filesIn(fs::path(path).parent_path().string()), 1u);  // no temporary left
  EXPECT_FALSE((*sink)->write("more"));
  EXPECT_FALSE((*sink)->close());
}

TEST(AtomicFileSink, ReplacesAnExistingFileWhole) {
  TempDir dir;
  const std::string path = dir.write("t.txt", "old content that is longer");
  auto sink = AtomicFileSink::open(path);
  ASSERT_TRUE(sink);
  ASSERT_TRUE((*sink)->write("new"));
  EXPECT_EQ(readFileBytes(path, 100).value(), "old content that is longer");
  ASSERT_TRUE((*sink)->close());
  EXPECT_EQ(readFileBytes(path, 100).value(), "new");
}

TEST(AtomicFileSink, AbandonedSinkLeavesNothing) {
  TempDir dir;
  const std::string path = dir.file("x.txt");
  {
    auto sink = AtomicFileSink::open(path);
    ASSERT_TRUE(sink);
    ASSERT_TRUE((*sink)->write("partial"));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(filesIn(fs::path(path).parent_path().string()), 0u);
}

TEST(AtomicFileSink, MissingFolderIsAnError) {
  TempDir dir;
  auto sink = AtomicFileSink::open(dir.file("no/such/dir/x.txt"));
  ASSERT_FALSE(sink);
  EXPECT_NE(sink.error().message.find("x.txt"), std::string::npos);
}

TEST(MemoryFileSink, StoresOnCloseOnly) {
  MemoryFileStore store;
  auto factory = memorySinkFactory(store);
  auto sink = factory("a.txt");
  ASSERT_TRUE(sink);
  ASSERT_TRUE((*sink)->write("abc"));
  EXPECT_EQ(store.find("a.txt"), nullptr);
  ASSERT_TRUE((*sink)->close());
  ASSERT_NE(store.find("a.txt"), nullptr);
  EXPECT_EQ(*store.find("a.txt"), "abc");
  EXPECT_TRUE(writeWholeFile(factory, "b.txt", "xyz"));
  EXPECT_EQ(*store.find("b.txt"), "xyz");
}

TEST(DiskSinkFactory, WritesRealFiles) {
  TempDir dir;
  ASSERT_TRUE(writeWholeFile(diskSinkFactory(), dir.file("d.txt"), "disk"));
  EXPECT_EQ(readFileBytes(dir.file("d.txt"), 100).value(), "disk");
  EXPECT_FALSE(readFileBytes(dir.file("d.txt"), 2));  // size limit
}

}  // namespace
}  // namespace slamr
