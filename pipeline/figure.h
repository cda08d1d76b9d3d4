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
  bool unicycle = false;  ///< draw its heading (Frame::heading)
};

/// A static disk obstacle, drawn filled grey.
struct SceneObstacle {
  std::string name;
  double x = 0, y = 0, radius = 0;
};

/// A named region of the spec, drawn as a light outline with its name: a disk
/// (x, y, radius) or a polygon (vertices x1 y1 x2 y2 ...; x, y is its centroid, where
/// the name is written).
struct SceneRegion {
  std::string name;
  bool polygon = false;
  double x = 0, y = 0, radius = 0;
  std::vector<double> vertices;
};

struct Scene {
  std::string title;
  double workspace_x = 0, workspace_y = 0, workspace_radius = 1;
  /// A rectangular workspace [x0, x1] × [y0, y1] instead of the disk.
  bool rectangle = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::vector<SceneRobot> robots;
  std::vector<SceneObstacle> obstacles;
  std::vector<SceneRegion> regions;
};

/// One sampling instant of the run.
struct Frame {
  double t = 0;
  std::vector<double> xy;       ///< x1 y1 x2 y2 ... (robot centres)
  std::vector<double> heading;  ///< θ per robot (read for unicycles only; may be empty)
  std::string state;            ///< automaton state name
  std::string active;           ///< active controllers, e.g. "pf1 pst4"
};

/// Picks `panels` frames (the first, the last, every automaton state change,
/// then evenly spaced times) and draws each as a panel with the workspace
/// boundary, the robots as labelled disks, the targets T_i dashed and the
/// trails so far; each panel title gives the time and the automaton state.  A unicycle
/// carries its heading: a line from its centre through the front of its disk.
std::string render_figure_svg(const Scene& scene, const std::vector<Frame>& frames, int panels = 12,
                              int columns = 4);

/// Indices of the frames render_figure_svg draws (exposed for tests).
std::vector<std::size_t> figure_panel_frames(const std::vector<Frame>& frames, int panels);

/// A standalone HTML page (inline SVG + script, no external resources) with
/// play/pause, a time slider and the automaton state, replaying `frames`.
std::string render_animation_html(const Scene& scene, const std::vector<Frame>& frames);

}  // namespace ltlc::pipeline
