// The metric table against what comes from it: the cell_metrics view's columns, the documented
// table of docs/results-schema.md and the check names of docs/evaluation.md.
#include "results/cell_metric_table.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "results/results_schema.hpp"
#include "results/sqlite_db.hpp"
#include "util/data_dir.hpp"
#include "util/text_file.hpp"

namespace ecosim {
namespace {

std::string doc(const std::string& file) {
  return read_text_file(data_dir().parent_path() / "docs" / file);
}

TEST(CellMetricTable, TheViewHasTheCellAndEveryColumnOfTheTableInOrder) {
  SqliteDb db = SqliteDb::open_memory("metric-table");
  ensure_results_schema(db);
  std::vector<std::string> want = {"campaign_id", "position", "policy", "environment", "cars"};
  for (const CellMetric& m : cell_metric_table()) {
    for (const MetricColumn& c : metric_columns(m)) want.push_back(c.name);
  }
  std::vector<std::string> have;
  SqliteStatement q(db, "SELECT name FROM pragma_table_info('cell_metrics')");
  while (q.step()) have.push_back(q.column_text(0));
  EXPECT_EQ(have, want);
}

TEST(CellMetricTable, TheLabelsViewHasEveryMetricWithTheColumnOfItsEstimate) {
  SqliteDb db = SqliteDb::open_memory("metric-labels");
  ensure_results_schema(db);
  SqliteStatement q(db, "SELECT metric, estimate_column, label, checkable FROM cell_metric_labels");
  for (const CellMetric& m : cell_metric_table()) {
    ASSERT_TRUE(q.step()) << m.name;
    EXPECT_EQ(q.column_text(0), m.name);
    const std::vector<MetricColumn> columns = metric_columns(m);
    EXPECT_EQ(q.column_text(1), columns[m.count_column.empty() ? 0 : 1].name);
    EXPECT_EQ(q.column_text(2), m.label);
    EXPECT_EQ(q.column_int(3), m.checkable ? 1 : 0);
  }
  EXPECT_FALSE(q.step());
}

TEST(CellMetricTable, NamesAreUniqueAndEveryMetricHasALabelAndAMeaning) {
  std::set<std::string> names, columns;
  for (const CellMetric& m : cell_metric_table()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_FALSE(m.label.empty()) << m.name;
    EXPECT_FALSE(m.meaning.empty()) << m.name;
    for (const MetricColumn& c : metric_columns(m)) EXPECT_TRUE(columns.insert(c.name).second);
    // A check bounds an estimate or an end of its interval.
    if (m.checkable) {
      EXPECT_NE(m.form, MetricForm::Value) << m.name;
    }
    if (m.form == MetricForm::Rate) {
      EXPECT_TRUE(m.value && m.lo && m.hi) << m.name;
    }
    if (m.form == MetricForm::Mean) {
      EXPECT_TRUE(m.value && m.half) << m.name;
    }
  }
}

TEST(CellMetricTable, TheDocsHoldItsTable) {
  const std::string table = cell_metrics_docs_table();
  EXPECT_NE(doc("results-schema.md").find(table), std::string::npos)
      << "docs/results-schema.md: the table of cell_metrics is not the metric table's; it is:\n"
      << table;
}

TEST(CellMetricTable, TheEvaluationDocNamesEveryCheckableMetric) {
  std::string names;
  for (const std::string& n : checkable_metric_names()) names += (names.empty() ? "" : ", ") + n;
  EXPECT_NE(doc("evaluation.md").find("metric: collision_rate      # " + names + "\n"),
            std::string::npos)
      << "docs/evaluation.md: the check example should list " << names;
}

}  // namespace
}  // namespace ecosim
