// Every key of the experiment and training tables is documented: a row of the key table in
// docs/experiment-config.md (training.*: docs/training.md; campaign files: docs/evaluation.md) that
// starts with the key and gives the values it takes as the reader says them.
#include <sstream>
#include <string>

#include "eval/campaign_keys.hpp"
#include "experiment/experiment_config_keys.hpp"
#include "support/error_matchers.hpp"
#include "training/training_config_keys.hpp"
#include "util/data_dir.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

std::string doc_row(const std::string& doc, const std::string& key) {
  std::istringstream in(doc);
  const std::string start = "| `" + key + "` |";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(start, 0) == 0) return line;
  }
  return {};
}

void expect_documented(const std::string& doc_file, const KeyInfo& k) {
  const std::string doc = read_text_file(data_dir().parent_path() / "docs" / doc_file);
  const std::string row = doc_row(doc, k.name);
  EXPECT_FALSE(row.empty()) << k.name << " has no row in docs/" << doc_file;
  EXPECT_NE(row.find(k.type), std::string::npos)
      << k.name << ": the row in docs/" << doc_file << " does not say '" << k.type << "'";
}

TEST(ConfigKeysDocs, EveryExperimentKeyIsInTheExperimentDoc) {
  for (const auto& k : experiment_keys().keys()) expect_documented("experiment-config.md", k);
}

TEST(ConfigKeysDocs, EveryTrainingKeyIsInTheTrainingDoc) {
  std::size_t training = 0;
  for (const auto& k : training_keys().keys()) {
    if (k.name.rfind("training.", 0) != 0) continue;  // the experiment's, checked above
    expect_documented("training.md", k);
    ++training;
  }
  EXPECT_EQ(training + experiment_keys().keys().size(), training_keys().keys().size());
}

TEST(ConfigKeysDocs, EveryCampaignKeyIsInTheEvaluationDoc) {
  for (const auto& k : campaign_keys().keys()) expect_documented("evaluation.md", k);
}

}  // namespace
}  // namespace ecosim
