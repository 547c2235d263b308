// `include:`: the top-level mappings of included files merge into the case; errors inside an
// included file name that file's position, errors about the include name the including entry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A lumped absorber on the pump of kBody, as an included file holds it.
const std::string kSnippet =
    "# designed absorber\n"  // 1
    "absorbers:\n"           // 2
    "  tmd:\n"               // 3
    "    type: lumped\n"     // 4
    "    at: pump\n"         // 5
    "    mass: 0.65\n"       // 6
    "    directions: [x]\n"  // 7
    "    k: [5.0e4]\n";      // 8

// kBase (lines 1-4), kBody (5), then the include (6).
std::string including(const std::string& list) { return kBase + kBody + "include: " + list + "\n"; }

TEST_F(ReadCase, IncludedMappingsMergeIntoTheCase) {
  fs::create_directories(dir_ / "sub");
  write(kSnippet, "snippet.yaml");
  write("loads:\n  push: [{type: force, at: pump, force: [1, 0, 0]}]\n", "sub/loads.yaml");
  const Case c = read_case(write(including("[snippet.yaml, sub/loads.yaml]") +
                                 "absorbers:\n  own: {type: lumped, at: pump.m1, mass: 1, "
                                 "directions: [z], k: [1.0e5]}\n"));
  ASSERT_EQ(c.absorbers.size(), 2u);
  EXPECT_EQ(c.absorbers[0].name, "own");  // the case's own definitions first
  EXPECT_EQ(c.absorbers[1].name, "tmd");
  EXPECT_DOUBLE_EQ(c.absorbers[1].k.at(0), 5.0e4);
  EXPECT_EQ(c.absorbers[1].where.file, (dir_ / "snippet.yaml").string());
  EXPECT_EQ(c.absorbers[1].where.line, 4);
  ASSERT_EQ(c.loads.count("push"), 1u);
  EXPECT_EQ(c.loads.at("push").at(0).where.file, (dir_ / "sub/loads.yaml").string());
  // the included absorber is built like one of the case's
  EXPECT_EQ(build_model(c).absorbers.size(), 2u);
}

TEST_F(ReadCase, IncludesNestRelativeToTheIncludingFile) {
  // sub/a.yaml includes b.yaml, found next to it (sub/b.yaml), not next to the case.
  fs::create_directories(dir_ / "sub");
  write("include: [b.yaml]\nmaterials: {alu: {E: 70e9, nu: 0.33, rho: 2700}}\n", "sub/a.yaml");
  write(kSnippet, "sub/b.yaml");
  const Case c = read_case(write(including("[sub/a.yaml]")));
  EXPECT_EQ(c.materials.count("alu"), 1u);
  ASSERT_EQ(c.absorbers.size(), 1u);
  EXPECT_EQ(c.absorbers[0].where.file, (dir_ / "sub/b.yaml").string());
}

TEST_F(ReadCase, ErrorInsideAnIncludedFileNamesThatFile) {
  std::string bad = kSnippet;
  bad.replace(bad.find("k: [5.0e4]"), 10, "k: [-5.0e4]");
  write(bad, "snippet.yaml");
  const std::string e = error_of(including("[snippet.yaml]"));
  EXPECT_THAT(e, StartsWith((dir_ / "snippet.yaml").string() + ":8:9: absorbers.tmd.k[0]: -5.0e4; "
                                                               "expected k > 0"));
}

TEST_F(ReadCase, ReferenceErrorInsideAnIncludedFileNamesThatFile) {
  std::string bad = kSnippet;
  bad.replace(bad.find("at: pump"), 8, "at: pmup");
  write(bad, "snippet.yaml");
  EXPECT_THAT(error_of(including("[snippet.yaml]")),
              StartsWith((dir_ / "snippet.yaml").string() + ":5:9: absorbers.tmd.at: 'pmup'"));
}

TEST_F(ReadCase, YamlSyntaxErrorInAnIncludedFileNamesThatFile) {
  write("absorbers:\n  tmd: {type: lumped, at: pump\n", "broken.yaml");
  EXPECT_THAT(error_of(including("[broken.yaml]")),
              StartsWith((dir_ / "broken.yaml").string() + ":3:1: YAML syntax error"));
}

TEST_F(ReadCase, NameDefinedInTheCaseAndAnIncludedFileIsAnError) {
  write(kSnippet, "snippet.yaml");
  const std::string e = error_of(including("[snippet.yaml]") +
                                 "absorbers:\n"  // 7
                                 "  tmd: {type: lumped, at: pump, mass: 1, directions: [z], "
                                 "k: [1.0e5]}\n");  // 8
  EXPECT_THAT(e, StartsWith((dir_ / "snippet.yaml").string() +
                            ":3:3: absorbers.tmd: 'tmd' is defined twice: first at " +
                            (dir_ / "case.yaml").string() + ":8:3;"));
}

TEST_F(ReadCase, NameDefinedInTwoIncludedFilesIsAnError) {
  write(kSnippet, "one.yaml");
  write(kSnippet, "two.yaml");
  EXPECT_THAT(error_of(including("[one.yaml, two.yaml]")),
              StartsWith((dir_ / "two.yaml").string() +
                         ":3:3: absorbers.tmd: 'tmd' is defined twice: first at " +
                         (dir_ / "one.yaml").string() + ":3:3;"));
}

TEST_F(ReadCase, NameClashAcrossKindsAndFilesNamesBothFiles) {
  // a node in the included file named like the case's body
  write("nodes: {pump: [0, 0, 1]}\n", "nodes.yaml");
  // (nodes are read before bodies: the case's body is the later definition)
  EXPECT_THAT(
      error_of(including("[nodes.yaml]")),
      StartsWith((dir_ / "case.yaml").string() +
                 ":5:10: bodies.pump: 'pump' is already the name of a node (nodes.pump at " +
                 (dir_ / "nodes.yaml").string() + ":1:9);"));
}

TEST_F(ReadCase, MissingIncludedFileIsAnErrorAtTheIncludeEntry) {
  EXPECT_THAT(error_of(including("[snippet.yaml, nowhere.yaml]")),
              StartsWith((dir_ / "case.yaml").string() +
                         ":6:11: include[0]: 'snippet.yaml': "
                         "cannot open the included file " +
                         (dir_ / "snippet.yaml").string() + " (No such file or directory)"));
}

TEST_F(ReadCase, IncludeCycleIsAnErrorAtTheEntryThatClosesIt) {
  write("include: [b.yaml]\n", "a.yaml");
  write("materials: {alu: {E: 70e9, nu: 0.33, rho: 2700}}\ninclude: [a.yaml]\n", "b.yaml");
  EXPECT_THAT(error_of(including("[a.yaml]")),
              StartsWith((dir_ / "b.yaml").string() +
                         ":2:11: include[0]: 'a.yaml' closes an include cycle (a.yaml -> b.yaml "
                         "-> a.yaml); expected no file to include itself"));
}

TEST_F(ReadCase, IncludingTheCaseItselfIsACycle) {
  EXPECT_THAT(error_of(including("[case.yaml]")),
              StartsWith((dir_ / "case.yaml").string() +
                         ":6:11: include[0]: 'case.yaml' closes an include cycle (case.yaml -> "
                         "case.yaml)"));
}

TEST_F(ReadCase, FileIncludedTwiceIsAnError) {
  fs::create_directories(dir_ / "sub");
  write(kSnippet, "snippet.yaml");
  write("include: [../snippet.yaml]\n", "sub/other.yaml");
  EXPECT_THAT(error_of(including("[snippet.yaml, sub/other.yaml]")),
              StartsWith((dir_ / "sub/other.yaml").string() +
                         ":1:11: include[0]: '../snippet.yaml' is already included (at " +
                         (dir_ / "case.yaml").string() + ":6:11);"));
}

TEST_F(ReadCase, IncludedFileMayHoldOnlyMappingsOfDefinitions) {
  write("mounts:\n  - {between: [pump.m1, ground], k: [1, 1, 1]}\n", "mounts.yaml");
  EXPECT_THAT(error_of(including("[mounts.yaml]")),
              StartsWith((dir_ / "mounts.yaml").string() +
                         ":1:1: mounts: not allowed in an included file: only the mappings of "
                         "named definitions"));
  write("absorber:\n  x: 1\n", "typo.yaml");
  EXPECT_THAT(error_of(including("[typo.yaml]")),
              StartsWith((dir_ / "typo.yaml").string() +
                         ":1:1: absorber: unknown key in an included file; allowed keys: include, "
                         "materials,"));
}

TEST_F(ReadCase, EmptyOrNonMappingIncludedFileIsAnError) {
  write("# nothing\n", "empty.yaml");
  EXPECT_THAT(error_of(including("[empty.yaml]")),
              StartsWith((dir_ / "case.yaml").string() +
                         ":6:11: include[0]: 'empty.yaml': the included file " +
                         (dir_ / "empty.yaml").string() + " is empty;"));
  write("- a\n- b\n", "list.yaml");
  EXPECT_THAT(error_of(including("[list.yaml]")),
              StartsWith((dir_ / "list.yaml").string() +
                         ":1:1: the top level of an included file is a list; expected a mapping"));
}

TEST_F(ReadCase, IncludeMustBeAListOfPaths) {
  EXPECT_THAT(error_of(including("snippet.yaml")),
              StartsWith((dir_ / "case.yaml").string() +
                         ":6:10: include: 'snippet.yaml'; expected a list of YAML files to "
                         "include"));
  EXPECT_THAT(error_of(including("[{file: x.yaml}]")),
              StartsWith((dir_ / "case.yaml").string() +
                         ":6:11: include[0]: a mapping; expected a YAML file path"));
  // an empty list includes nothing
  EXPECT_NO_THROW(read_case(write(including("[]"))));
}

}  // namespace
}  // namespace tmdfe::study::test
