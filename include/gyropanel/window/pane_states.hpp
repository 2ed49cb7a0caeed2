#pragma once
// What the side pane's tabs keep between frames: the table editor's selection and focus, and
// the analysis views' zoom, camera and convergence study.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "gyropanel/document/table_document.hpp"
#include "gyropanel/render/analysis_views.hpp"
#include "gyropanel/session/convergence_job.hpp"
#include "gyropanel/window/layer_names.hpp"

namespace gyropanel::window {

// What the table widget keeps between frames.
struct TablePanelState {
  RowId selected = 0;  // the row the row buttons act on; 0 = none
  // A cell to give the keyboard to (and scroll to), from a click on a message.
  RowId focus_row = 0;
  std::size_t focus_column = 0;
  bool focus_pending = false;
  bool scroll_pending = false;
  // Messages by cell, rebuilt when the table changes: key_of(row, column).
  std::uint64_t indexed_revision = ~std::uint64_t(0);
  std::string indexed_path;
  std::unordered_map<std::uint64_t, std::string> problems;
  std::unordered_map<std::uint64_t, bool> problem_is_error;
  // The header cell being renamed, and its text.
  int rename_column = -1;
  std::string rename_text;

  static std::uint64_t key_of(std::size_t row, long long column) {  // column -1: the whole row
    const std::uint64_t r = row == kHeaderRow ? 0 : std::uint64_t(row) + 1;
    return (r << 16) | std::uint64_t(column + 1);
  }
  void reset() { *this = TablePanelState{}; }
};

// What the flight settings tab keeps between frames: the box being typed in, and the failure
// about to be added.
struct SettingsPanelState {
  // The text of each box being typed in, by SettingKey (a click from one box to another
  // ends one and starts the other in the same frame).
  std::array<std::optional<std::string>, kSettingKeyCount> typing;
  int error_key = -1;  // the box whose last text could not be read, and why
  std::string error;
  int add_kind = 0;       // FailureKind of the failure to add
  double add_at_s = 0.0;  // from when, flight time
  std::string add_wind;   // the wind layer to add, FROM_DEG@KT[@ALT_FT], and why it does not read
  std::string wind_error;
};

// What the pane's view tabs keep between frames.
struct AnalysisPaneState {
  views::TimePlotState speed, displacement;
  bool speed_stacked = false, displacement_stacked = false;
  views::PathViewState path;
  bool path_3d_only = false;
  // The convergence study runs in the background for the flight being shown.
  session::FlightConvergence study;
  views::ConvergenceViewState convergence;
  int integrator = -1;  // the scheme chosen in the tab; -1: the app's --integrator
  // The imported track's fixes on the Path tab, read when the track or the origin changes.
  std::string recorded_key;                   // track path and origin they were read for
  std::optional<std::vector<Vec3>> recorded;  // nothing: no track, or it could not be read
  std::string recorded_note;                  // why a track setting draws no dots
};

}  // namespace gyropanel::window
