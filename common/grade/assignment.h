// Assignments: a step turned into a task (assignments/<id>/assignment.toml, docs/grading.md). A student
// writes the TODO regions cut from our reference shaders; the grader renders reference and submission and
// compares them test by test. Reference shaders mark a region with two comment lines:
//     // TODO(name) begin
//     ... the lines the student writes ...
//     // TODO(name) end
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/i18n/text.h"

namespace cglab::grade {

// When a comparison passes, and the ramp from full to no credit (docs/grading.md, "Credit").
struct Thresholds {
  int levels = 2;              // colour: a pixel fails when a channel differs by more than (levels + 0.5)/255
  double maxAngleDeg = 1;      // normal: fails when it is more than this far from the reference's
  double lengthTol = 1e-3;     // normal: fails when |N| differs from the reference's |N| by more
  double fullShare = 0.01;     // share of failing pixels at or below which a set earns full credit
  double zeroShare = 0.10;     // ... at or above which it earns none; linear in between
  double fullPsnr = 40;        // colour PSNR (dB) at or above which a set earns full credit
  double zeroPsnr = 25;        // ... at or below which it earns none; linear in between
};

// One region a student writes: its marker name, the shader file holding it, and what the kit puts there.
struct Todo {
  std::string name, file;          // file: relative to shaders/
  Bilingual hint;                  // comment lines the starter kit shows instead, in both languages
  std::string placeholder;         // and the code lines
};

struct GradeTest {
  std::string id;                          // names files (diff images)
  Bilingual name, hint;                    // hint: shown when it loses credit
  double points = 0;
  bool color = false, normal = false;      // what is compared: the shaded colour, the `normal` AOV
  std::vector<std::string> setTexts;       // each parameter set as written: "a=0.25 b=100"
  std::vector<std::vector<std::string>> sets;  // ... split into --set assignments
  Thresholds limits;
};

// A calibration variant (assignments/<id>/variants.toml): the reference shaders with some TODO regions
// replaced. A rewrite (an equivalent) must score full marks, a mutant below half on at least one test.
struct Variant {
  std::string id;
  bool mutant = false;
  std::map<std::string, std::string> regions;  // TODO name -> the lines in place of the reference's
};

struct Assignment {
  std::filesystem::path dir;               // the folder of assignment.toml
  std::string id, step, title;
  // The course's language, for a report made where no language was chosen (Gradescope grades without a
  // locale): "zh", "en", or "" (English)
  std::string language;
  // What the Chinese report and kit lack: each test's name_zh, hint_zh where it has a hint ("torus: name_zh"),
  // each TODO's hint_zh ("TODO(bump): hint_zh"), the kit's README.zh.md; `cglab assignment check` refuses the
  // assignment while any is missing
  std::vector<std::string> missingChinese;
  int width = 128, height = 96;            // every render's size
  double timeLimitS = 10;                  // per render (a submission's: or 5x its reference's time, if longer)
  double submissionLimitS = 180;           // a whole submission's renders together; after it, sets are not run
  std::vector<std::string> shaders;        // the step's stages, relative to shaders/ (the kit holds these)
  std::vector<std::string> files;          // the files a student edits and submits, relative to shaders/
  std::vector<Todo> todos;
  std::vector<GradeTest> tests;
  std::vector<Variant> variants;
  double maxScore() const;
};

// An assignment id (a folder under assignments/), an assignment folder, or its assignment.toml. Throws
// InputError naming the file and line of anything wrong, including TODO markers missing from the shaders.
Assignment loadAssignment(const std::string& idOrPath);
std::vector<std::string> assignmentIds();  // the folders under the source tree's assignments/

// A shader split at its TODO markers: the lines outside every region (markers included, in order) and each
// region's lines by name. Throws InputError (file:line) on an unpaired or repeated marker.
struct TodoSplit {
  std::vector<std::string> outside;
  std::map<std::string, std::vector<std::string>> regions;
};
TodoSplit splitTodos(const std::string& source, const std::string& file);
// The starter version of a reference shader: each region's lines replaced by its hint and placeholder.
std::string starterSource(const Assignment& a, const std::string& file);

// A shader as a kit shows it: regions our shaders mark with
//     // HIDDEN(name) begin
//     ... lines that would show what TODO(name) asks for ...
//     // kit: the line the kit has instead
//     // HIDDEN(name) end
// give way to their `// kit:` lines (uncommented) when the assignment has a TODO(name); the markers go too.
// Throws InputError (file:line) on an unpaired marker.
std::string hideAnswers(const Assignment& a, const std::string& source, const std::string& file);

// The shader files a kit needs: the stages and everything they include, relative to shaders/.
std::vector<std::string> kitShaders(const Assignment& a);
// `cglab assignment make`: README.md (the task and its grading), shaders/ (the step's files, the student's
// with the TODO regions cut), `run` (the step in a window with these shaders) and `grade` (cglab grade here).
void writeKit(const Assignment& a, const std::filesystem::path& dir);
// `cglab assignment solution`: the reference versions of the student's files, laid out as in the kit.
void writeSolution(const Assignment& a, const std::filesystem::path& dir);
// `cglab assignment variant`: the student's files of a variant, laid out as in the kit.
void writeVariant(const Assignment& a, const Variant& v, const std::filesystem::path& dir);
const Variant& findVariant(const Assignment& a, const std::string& id);  // InputError naming the known ones

// What a submission folder may hold: more is not looked at (a zip bomb, a home folder uploaded by mistake).
constexpr size_t kMaxSubmissionFiles = 1000;
constexpr std::uintmax_t kMaxShaderBytes = 256 * 1024;  // a submitted shader; ours are 2 to 8 KiB

// The submitted file for each student file: DIR/shaders/<path> if present, else the one file of that name
// anywhere under DIR. `problems` gets a line per file missing, submitted twice or too large, and one when the
// folder holds more than kMaxSubmissionFiles files.
std::map<std::string, std::filesystem::path> findSubmittedFiles(const Assignment& a, const std::filesystem::path& dir,
                                                                std::vector<std::string>& problems);

}  // namespace cglab::grade
