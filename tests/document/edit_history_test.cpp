// EditHistory over TableDocument: random edit sequences undone and redone exactly, the
// redo stack, the dirty flag and the save point, typing merged into one step, memory.
#include "gyropanel/document/edit_history.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "gyropanel/document/table_document.hpp"
#include "gyropanel/model/csv.hpp"

namespace gyropanel {
namespace {

constexpr const char* kStart =
    "\xEF\xBB\xBF# top comment\r\n"
    "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\r\n"
    "0,0,0,0,0,Start\r\n"
    "1,100,0,0,2.50,\"Take-off, then climb\"\r\n"
    "# before row 2\r\n"
    "2,120,5,90,1.0,  \"Turn\"  \r\n"
    ",,,,,\r\n"
    "3,120,0,90,1,Level\r\n"
    "# the end";

const std::vector<std::string> kTexts = {"", "0", "2.50", "-3", "x,y", "\"q\"", "two\nlines", " pad ", "#c", "12km"};

// One random edit of any kind (many are refused, e.g. out of range: then it is empty).
Change random_edit(TableDocument& doc, std::mt19937& rng) {
  const auto pick = [&](std::size_t n) { return n == 0 ? 0 : std::size_t(rng() % n); };
  const std::size_t rows = doc.row_count();
  const std::string& text = kTexts[pick(kTexts.size())];
  switch (rng() % 12) {
    case 0:
    case 1:
    case 2: return doc.set_cell(pick(rows), pick(doc.column_count() + 1), text);
    case 3: return doc.insert_row(pick(rows + 1));
    case 4: return doc.duplicate_row(pick(rows));
    case 5: return rows > 1 ? doc.delete_row(pick(rows)) : Change{};
    case 6: return doc.move_row(pick(rows), pick(rows));
    case 7: {
      const ColumnKind kinds[] = {ColumnKind::RollDeg, ColumnKind::PitchDeg, ColumnKind::Note, ColumnKind::Maneuver};
      return doc.add_column(kinds[pick(4)]);
    }
    case 8: return doc.remove_column(pick(doc.column_count()));
    case 9: return doc.set_note(pick(rows), text);
    case 10: return doc.rename_column(pick(doc.column_count()), rng() % 2 ? "note" : "roll_deg");
    default: return doc.fit_row_to_header(pick(rows));
  }
}

std::vector<std::string> texts(const TableRecord& r) {
  std::vector<std::string> out;
  for (const Cell& c : r.cells) out.push_back(c.text);
  if (out.empty()) out.emplace_back();  // written as "", a record of one empty cell
  return out;
}

// Rows whose cells are all written empty and unquoted are skipped by the reader.
bool written_empty(const TableRecord& r) {
  return r.cells.size() >= 2 && std::all_of(r.cells.begin(), r.cells.end(), [](const Cell& c) {
           const std::string w = c.raw.empty() ? csv::escape_field(c.text) : c.raw;
           return w.find_first_not_of(" \t") == std::string::npos;
         });
}

// Whatever the edits, what is written reads back as the same table.
void expect_reads_back(const TableDocument& doc) {
  const TableDocument again = TableDocument::from_text(doc.serialize(), "t.csv");
  ASSERT_EQ(again.has_header(), doc.has_header());
  EXPECT_EQ(texts(again.header()), texts(doc.header()));
  std::vector<std::vector<std::string>> kept;
  for (std::size_t r = 0; r < doc.row_count(); ++r)
    if (!written_empty(doc.row(r))) kept.push_back(texts(doc.row(r)));
  ASSERT_EQ(again.row_count(), kept.size()) << doc.serialize();
  for (std::size_t r = 0; r < kept.size(); ++r) EXPECT_EQ(texts(again.row(r)), kept[r]) << doc.serialize();
}

std::vector<RowId> ids(const TableDocument& doc) {
  std::vector<RowId> out;
  for (std::size_t r = 0; r < doc.row_count(); ++r) out.push_back(doc.row_id(r));
  return out;
}

TEST(EditHistory, RandomEditsUndoAndRedoExactly) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    std::mt19937 rng(seed);
    TableDocument doc = TableDocument::from_text(kStart, "t.csv");
    EditHistory history;
    std::vector<std::string> states{doc.serialize()};
    std::vector<std::vector<RowId>> row_ids{ids(doc)};
    for (int i = 0; i < 150; ++i) {
      Change undo = random_edit(doc, rng);
      if (undo.empty()) {
        ASSERT_EQ(doc.serialize(), states.back()) << "an empty change changed the document";
        continue;
      }
      history.record(std::move(undo));
      expect_reads_back(doc);
      ASSERT_FALSE(testing::Test::HasFailure()) << "seed " << seed << " edit " << i;
      states.push_back(doc.serialize());
      row_ids.push_back(ids(doc));
    }
    ASSERT_EQ(history.undo_count(), states.size() - 1);
    for (std::size_t k = states.size() - 1; k > 0; --k) {
      ASSERT_TRUE(history.undo(doc));
      ASSERT_EQ(doc.serialize(), states[k - 1]) << "seed " << seed << " step " << k;
      ASSERT_EQ(ids(doc), row_ids[k - 1]);
    }
    EXPECT_FALSE(history.undo(doc));
    EXPECT_EQ(doc.serialize(), kStart);
    EXPECT_FALSE(history.dirty());
    for (std::size_t k = 1; k < states.size(); ++k) {
      ASSERT_TRUE(history.redo(doc));
      ASSERT_EQ(doc.serialize(), states[k]) << "seed " << seed << " step " << k;
    }
    EXPECT_FALSE(history.redo(doc));
    EXPECT_EQ(ids(doc), row_ids.back());
  }
}

TEST(EditHistory, ANewEditAfterUndoClearsTheRedoSteps) {
  TableDocument doc = TableDocument::from_text(kStart, "t.csv");
  EditHistory history;
  history.record(doc.set_cell(0, 5, "A"));
  history.record(doc.set_cell(0, 5, "B"));
  ASSERT_TRUE(history.undo(doc));
  EXPECT_EQ(doc.cell_text(0, 5), "A");
  EXPECT_TRUE(history.can_redo());
  EXPECT_EQ(history.redo_label(), "Edit note in row 0");
  history.record(doc.set_cell(0, 5, "C"));
  EXPECT_FALSE(history.can_redo());
  EXPECT_FALSE(history.redo(doc));
  ASSERT_TRUE(history.undo(doc));
  EXPECT_EQ(doc.cell_text(0, 5), "A");
  ASSERT_TRUE(history.undo(doc));
  EXPECT_EQ(doc.cell_text(0, 5), "Start");
}

TEST(EditHistory, EmptyChangesAreNotSteps) {
  TableDocument doc = TableDocument::from_text(kStart, "t.csv");
  EditHistory history;
  history.record(doc.set_cell(0, 5, "Start"));  // same text
  history.record(doc.delete_row(99));
  EXPECT_FALSE(history.can_undo());
  EXPECT_FALSE(history.dirty());
}

TEST(EditHistory, DirtyIsRelativeToTheSavePoint) {
  TableDocument doc = TableDocument::from_text(kStart, "t.csv");
  EditHistory history;
  EXPECT_FALSE(history.dirty());
  history.record(doc.insert_row(1));
  EXPECT_TRUE(history.dirty());
  history.undo(doc);
  EXPECT_FALSE(history.dirty());  // back to what is on disk
  history.redo(doc);
  EXPECT_TRUE(history.dirty());
  history.mark_saved();
  EXPECT_FALSE(history.dirty());
  history.record(doc.set_cell(1, 1, "50"));
  EXPECT_TRUE(history.dirty());
  history.undo(doc);
  EXPECT_FALSE(history.dirty());
  history.undo(doc);  // before the save
  EXPECT_TRUE(history.dirty());
  history.redo(doc);
  EXPECT_FALSE(history.dirty());
  history.undo(doc);
  history.record(doc.set_cell(0, 1, "7"));  // the saved state was a redo away: now gone
  EXPECT_TRUE(history.dirty());
  while (history.undo(doc)) EXPECT_TRUE(history.dirty());
  history.clear(false);  // e.g. restored from a recovery file
  EXPECT_TRUE(history.dirty());
  history.clear();
  EXPECT_FALSE(history.dirty());
}

TEST(EditHistory, TypingInOneCellIsOneStep) {
  TableDocument doc = TableDocument::from_text(kStart, "t.csv");
  EditHistory history;
  using M = EditHistory::Merge;
  for (const char* t : {"1", "12", "120", "1205"}) history.record(doc.set_cell(2, 1, t), M::Typing);
  EXPECT_EQ(history.undo_count(), 1u);
  history.record(doc.set_cell(2, 2, "3"), M::Typing);  // another cell: a new step
  history.record(doc.set_cell(2, 2, "33"), M::Typing);
  EXPECT_EQ(history.undo_count(), 2u);
  history.end_typing();  // focus left the cell
  history.record(doc.set_cell(2, 2, "333"), M::Typing);
  EXPECT_EQ(history.undo_count(), 3u);
  history.mark_saved();
  history.record(doc.set_cell(2, 2, "3333"), M::Typing);  // not merged across the save
  EXPECT_EQ(history.undo_count(), 4u);
  history.undo(doc);
  EXPECT_FALSE(history.dirty());
  EXPECT_EQ(doc.cell_text(2, 2), "333");
  history.undo(doc);
  history.undo(doc);
  EXPECT_EQ(doc.cell_text(2, 2), "5");
  history.undo(doc);
  EXPECT_EQ(doc.cell_text(2, 1), "120");
  EXPECT_EQ(doc.serialize(), kStart);
}

std::string big_table(int rows) {
  std::string text = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
  for (int i = 1; i < rows; ++i) text += std::to_string(i) + ",180,0," + std::to_string(i * 3) + ",0.5,turn\n";
  return text;
}

TEST(EditHistory, ThousandsOfEditsOfAThousandRowsStaySmall) {
  const std::string start = big_table(1000);
  TableDocument doc = TableDocument::from_text(start, "big.csv");
  EditHistory history;
  std::mt19937 rng(7);
  for (int i = 0; i < 3000; ++i) {
    const std::size_t r = 1 + rng() % (doc.row_count() - 1);
    switch (i % 5) {
      case 0: history.record(doc.insert_row(1)); break;  // renumbers every row below
      case 1: history.record(doc.delete_row(r)); break;
      case 2: history.record(doc.move_row(r, 1 + rng() % (doc.row_count() - 1))); break;
      default: history.record(doc.set_cell(r, 1, std::to_string(rng() % 300)), EditHistory::Merge::Typing);
    }
  }
  EXPECT_GT(history.undo_count(), 2000u);
  EXPECT_LT(history.memory_bytes(), std::size_t(4) << 20) << history.memory_bytes();
  while (history.undo(doc)) {
  }
  EXPECT_EQ(doc.serialize(), start);
}

TEST(EditHistory, OldestStepsGoWhenOverBudget) {
  TableDocument doc = TableDocument::from_text(big_table(50), "t.csv");
  EditHistory history(4096);
  for (int i = 0; i < 200; ++i) history.record(doc.set_cell(1 + i % 40, 1, std::to_string(i)));
  EXPECT_LE(history.memory_bytes(), 4096u);
  EXPECT_LT(history.undo_count(), 200u);
  EXPECT_GT(history.undo_count(), 0u);
  while (history.undo(doc)) {
  }
  EXPECT_TRUE(history.dirty());  // the saved state fell off the end
}

}  // namespace
}  // namespace gyropanel
