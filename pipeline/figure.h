#pragma once
/// \file
/// Pictures of a closed-loop run: `figure.svg`, a grid of snapshots like the
/// paper's Fig. 4, and `animation.html`, a self-contained page that plays the
/// run. Both are deterministic text (fixed number formatting, no time stamps).

#include <string>
#include <vector>

namespace ltlc::pipeline {

struct SceneRobot {
  std::string name;
  double radius = 0.05;
  double goal_x = 0, goal_y = 0;
};

struct Scene {
  std::string title;
  double workspace_x = 0, workspace_y = 0, workspace_radius = 1;
  std::vector<SceneRobot> robots;
};

/// One sampling instant of the run.
struct Frame {
  double t = 0;
  std::vector<double> xy;  ///< x1 y1 x2 y2 ... (robot centres)
  std::string state;       ///< automaton state name
  std::string active;      ///< active controllers, e.g. "pf1 pst4"
};

/// Picks `panels` frames (the first, the last, every automaton state change,
/// then evenly spaced times) and draws each as a panel with the workspace
/// boundary, the robots as labelled disks, the targets T_i dashed and the
/// trails so far; each panel title gives the time and the automaton state.
std::string render_figure_svg(const Scene& scene, const std::vector<Frame>& frames, int panels = 12,
                              int columns = 4);

/// Indices of the frames render_figure_svg draws (exposed for tests).
std::vector<std::size_t> figure_panel_frames(const std::vector<Frame>& frames, int panels);

/// A standalone HTML page (inline SVG + script, no external resources) with
/// play/pause, a time slider and the automaton state, replaying `frames`.
std::string render_animation_html(const Scene& scene, const std::vector<Frame>& frames);

}  // namespace ltlc::pipeline
