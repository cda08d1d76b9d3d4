#include "pipeline/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "verify/report.h"

namespace ltlc::pipeline {

namespace {

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s(buf);
  // Trim trailing zeros for compactness ("0.1000" -> "0.1", "-0" -> "0").
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

using verify::xml_escape;

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                   "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
const char* color(std::size_t i) { return kColors[i % (sizeof kColors / sizeof kColors[0])]; }

struct Box {
  double x0, y0, x1, y1;
};

// The region shown: all positions and goals with a margin, clipped to the
// workspace's bounding box.
Box view_box(const Scene& scene, const std::vector<Frame>& frames) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  double rmax = 0;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  };
  for (const SceneRobot& r : scene.robots) {
    grow(r.goal_x, r.goal_y);
    rmax = std::max(rmax, r.radius);
  }
  for (const Frame& f : frames)
    for (std::size_t i = 0; i + 1 < f.xy.size(); i += 2) grow(f.xy[i], f.xy[i + 1]);
  // The map (a rectangle, obstacles, regions) is part of the picture; the paper's open
  // disk world is framed by its robots alone.
  if (scene.rectangle) {
    grow(scene.x0, scene.y0);
    grow(scene.x1, scene.y1);
  }
  for (const SceneObstacle& o : scene.obstacles) {
    grow(o.x - o.radius, o.y - o.radius);
    grow(o.x + o.radius, o.y + o.radius);
  }
  for (const SceneRegion& g : scene.regions) {
    if (!g.polygon) {
      grow(g.x - g.radius, g.y - g.radius);
      grow(g.x + g.radius, g.y + g.radius);
    }
    for (std::size_t i = 0; i + 1 < g.vertices.size(); i += 2)
      grow(g.vertices[i], g.vertices[i + 1]);
  }
  if (x0 > x1) {
    x0 = scene.workspace_x - scene.workspace_radius;
    x1 = scene.workspace_x + scene.workspace_radius;
    y0 = scene.workspace_y - scene.workspace_radius;
    y1 = scene.workspace_y + scene.workspace_radius;
  }
  double margin = std::max({3 * rmax, 0.08 * (x1 - x0), 0.08 * (y1 - y0), 1e-3});
  Box b{x0 - margin, y0 - margin, x1 + margin, y1 + margin};
  // Keep panels from being extremely flat: at least 40% as tall as wide.
  double w = b.x1 - b.x0, h = b.y1 - b.y0;
  if (h < 0.4 * w) {
    double c = 0.5 * (b.y0 + b.y1);
    b.y0 = c - 0.2 * w;
    b.y1 = c + 0.2 * w;
  }
  return b;
}

// The workspace boundary, the regions and the obstacles of one panel (drawn under the
// robots), in panel pixels.
template <class FX, class FY>
std::string map_svg(const Scene& scene, double scale, FX X, FY Y) {
  std::string s;
  if (scene.rectangle) {
    s += "<rect class=\"workspace\" x=\"" + num(X(scene.x0)) + "\" y=\"" + num(Y(scene.y1)) +
         "\" width=\"" + num((scene.x1 - scene.x0) * scale) + "\" height=\"" +
         num((scene.y1 - scene.y0) * scale) +
         "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
  } else {
    s += "<circle class=\"workspace\" cx=\"" + num(X(scene.workspace_x)) + "\" cy=\"" +
         num(Y(scene.workspace_y)) + "\" r=\"" + num(scene.workspace_radius * scale) +
         "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
  }
  for (const SceneRegion& g : scene.regions) {
    const std::string style =
        "\" fill=\"#f2e394\" fill-opacity=\"0.35\" stroke=\"#b59a00\" stroke-dasharray=\"4,2\"/>\n";
    double lx = X(g.x), ly = Y(g.y);
    if (g.polygon) {
      // The name goes at (x, y), the centroid: the vertex mean of a non-convex room can
      // lie outside it.
      std::string pts;
      const std::size_t n = g.vertices.size() / 2;
      for (std::size_t i = 0; i < n; ++i) {
        pts +=
            (i ? " " : "") + num(X(g.vertices[2 * i]), 2) + "," + num(Y(g.vertices[2 * i + 1]), 2);
      }
      s += "<polygon class=\"region\" data-region=\"" + xml_escape(g.name) + "\" points=\"" + pts +
           style;
    } else {
      s += "<circle class=\"region\" data-region=\"" + xml_escape(g.name) + "\" cx=\"" + num(lx) +
           "\" cy=\"" + num(ly) + "\" r=\"" + num(g.radius * scale) + style;
    }
    s += "<text class=\"region-label\" x=\"" + num(lx) + "\" y=\"" + num(ly + 3) +
         "\" font-size=\"9\" text-anchor=\"middle\" fill=\"#7a6700\">" + xml_escape(g.name) +
         "</text>\n";
  }
  for (const SceneObstacle& o : scene.obstacles) {
    s += "<circle class=\"obstacle\" data-obstacle=\"" + xml_escape(o.name) + "\" cx=\"" +
         num(X(o.x)) + "\" cy=\"" + num(Y(o.y)) + "\" r=\"" + num(o.radius * scale) +
         "\" fill=\"#888\" stroke=\"#444\"/>\n";
  }
  return s;
}

}  // namespace

std::vector<std::size_t> figure_panel_frames(const std::vector<Frame>& frames, int panels) {
  std::vector<std::size_t> out;
  if (frames.empty() || panels <= 0) return out;
  std::set<std::size_t> chosen{0, frames.size() - 1};
  for (std::size_t i = 1; i < frames.size() && static_cast<int>(chosen.size()) < panels; ++i) {
    if (frames[i].state != frames[i - 1].state || frames[i].active != frames[i - 1].active) {
      chosen.insert(i);
    }
  }
  // Fill the rest with evenly spaced times (largest gaps first).
  while (static_cast<int>(chosen.size()) < panels && chosen.size() < frames.size()) {
    std::vector<std::size_t> v(chosen.begin(), chosen.end());
    std::size_t best_gap = 0, best_at = 0;
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
      if (v[k + 1] - v[k] > best_gap) {
        best_gap = v[k + 1] - v[k];
        best_at = v[k] + best_gap / 2;
      }
    }
    if (best_gap < 2) break;
    chosen.insert(best_at);
  }
  out.assign(chosen.begin(), chosen.end());
  return out;
}

std::string render_figure_svg(const Scene& scene, const std::vector<Frame>& frames, int panels,
                              int columns) {
  std::vector<std::size_t> picks = figure_panel_frames(frames, panels);
  Box box = view_box(scene, frames);
  const double pw = 320;  // panel width in px
  const double scale = pw / (box.x1 - box.x0);
  const double ph = (box.y1 - box.y0) * scale;
  const double title_h = 22, gap = 10;
  int n = static_cast<int>(picks.size());
  int cols = std::max(1, std::min(columns, n));
  int rows = (n + cols - 1) / cols;
  double width = cols * (pw + gap) + gap;
  double height = rows * (ph + title_h + gap) + gap + 28;
  auto X = [&](double x) { return (x - box.x0) * scale; };
  auto Y = [&](double y) { return (box.y1 - y) * scale; };

  std::string s;
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width, 1) + "\" height=\"" +
       num(height, 1) + "\" viewBox=\"0 0 " + num(width, 1) + " " + num(height, 1) +
       "\" font-family=\"sans-serif\">\n";
  s += "<title>" + xml_escape(scene.title) + "</title>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num(gap, 1) + "\" y=\"20\" font-size=\"15\" font-weight=\"bold\">" +
       xml_escape(scene.title) + "</text>\n";
  for (int p = 0; p < n; ++p) {
    const Frame& f = frames[picks[static_cast<std::size_t>(p)]];
    double ox = gap + (p % cols) * (pw + gap);
    double oy = 28 + gap + (p / cols) * (ph + title_h + gap);
    char letter = static_cast<char>('a' + (p % 26));
    s += "<g class=\"panel\" id=\"panel-" + std::string(1, letter) + "\" transform=\"translate(" +
         num(ox, 1) + "," + num(oy, 1) + ")\">\n";
    s += "<text class=\"panel-title\" x=\"0\" y=\"15\" font-size=\"13\">(" +
         std::string(1, letter) + ") t = " + num(f.t, 2) + " s, state " + xml_escape(f.state) +
         (f.active.empty() ? "" : ", " + xml_escape(f.active)) + "</text>\n";
    s += "<g transform=\"translate(0," + num(title_h, 1) + ")\">\n";
    s += "<clipPath id=\"clip-" + std::string(1, letter) + "\"><rect width=\"" + num(pw, 1) +
         "\" height=\"" + num(ph, 1) + "\"/></clipPath>\n";
    s += "<rect width=\"" + num(pw, 1) + "\" height=\"" + num(ph, 1) +
         "\" fill=\"#fafafa\" stroke=\"#999\"/>\n";
    s += "<g clip-path=\"url(#clip-" + std::string(1, letter) + ")\">\n";
    s += map_svg(scene, scale, X, Y);
    for (std::size_t i = 0; i < scene.robots.size(); ++i) {
      const SceneRobot& r = scene.robots[i];
      s += "<circle class=\"target\" cx=\"" + num(X(r.goal_x)) + "\" cy=\"" + num(Y(r.goal_y)) +
           "\" r=\"" + num(r.radius * scale) + "\" fill=\"none\" stroke=\"" + color(i) +
           "\" stroke-dasharray=\"3,2\"/>\n";
      s += "<text class=\"target-label\" x=\"" + num(X(r.goal_x) + r.radius * scale + 1) +
           "\" y=\"" + num(Y(r.goal_y) - r.radius * scale) + "\" font-size=\"9\" fill=\"" +
           color(i) + "\">T" + std::to_string(i + 1) + "</text>\n";
      // Trail up to this frame (subsampled to at most ~200 points).
      std::size_t upto = picks[static_cast<std::size_t>(p)];
      std::size_t stride = std::max<std::size_t>(1, upto / 200);
      std::string pts;
      for (std::size_t k = 0; k <= upto; k += stride) {
        if (frames[k].xy.size() < 2 * i + 2) continue;
        pts += num(X(frames[k].xy[2 * i]), 2) + "," + num(Y(frames[k].xy[2 * i + 1]), 2) + " ";
      }
      pts += num(X(f.xy[2 * i]), 2) + "," + num(Y(f.xy[2 * i + 1]), 2);
      s += "<polyline class=\"trail\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + color(i) +
           "\" stroke-width=\"1\" opacity=\"0.6\"/>\n";
    }
    for (std::size_t i = 0; i < scene.robots.size(); ++i) {
      const SceneRobot& r = scene.robots[i];
      double cx = X(f.xy[2 * i]), cy = Y(f.xy[2 * i + 1]);
      s += "<circle class=\"robot\" data-robot=\"" + xml_escape(r.name) + "\" cx=\"" + num(cx) +
           "\" cy=\"" + num(cy) + "\" r=\"" + num(r.radius * scale) + "\" fill=\"" + color(i) +
           "\"/>\n";
      s += "<text class=\"robot-label\" x=\"" + num(cx) + "\" y=\"" + num(cy + 3) +
           "\" font-size=\"9\" text-anchor=\"middle\" fill=\"white\">" + xml_escape(r.name) +
           "</text>\n";
      if (r.unicycle && i < f.heading.size()) {
        // From the centre to 1.6 r ahead: it shows beyond the disk in every panel.
        const double len = 1.6 * r.radius * scale, th = f.heading[i];
        s += "<line class=\"heading\" data-robot=\"" + xml_escape(r.name) + "\" x1=\"" + num(cx) +
             "\" y1=\"" + num(cy) + "\" x2=\"" + num(cx + len * std::cos(th)) + "\" y2=\"" +
             num(cy - len * std::sin(th)) + "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
      }
    }
    s += "</g>\n</g>\n</g>\n";
  }
  s += "</svg>\n";
  return s;
}

std::string render_animation_html(const Scene& scene, const std::vector<Frame>& frames) {
  Box box = view_box(scene, frames);
  // Data: one array per frame [t, state index, active index, x1, y1, ...].
  std::vector<std::string> states, actives;
  auto index_of = [](std::vector<std::string>& v, const std::string& s) {
    auto it = std::find(v.begin(), v.end(), s);
    if (it != v.end()) return static_cast<std::size_t>(it - v.begin());
    v.push_back(s);
    return v.size() - 1;
  };
  std::string data = "[";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    if (k) data += ",";
    data += "[" + num(f.t, 3) + "," + std::to_string(index_of(states, f.state)) + "," +
            std::to_string(index_of(actives, f.active));
    for (double v : f.xy) data += "," + num(v, 4);
    // Then the unicycles' headings, in robot order (ROBOTS[i].h is the index).
    for (std::size_t i = 0; i < scene.robots.size(); ++i)
      if (scene.robots[i].unicycle) data += "," + num(i < f.heading.size() ? f.heading[i] : 0.0, 4);
    data += "]";
  }
  data += "]";
  // JSON string literal safe inside <script> (no "</script>" can appear).
  auto json_string = [](const std::string& v) {
    std::string out = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') out += '\\';
      if (c == '<') {
        out += "\\u003c";
        continue;
      }
      if (static_cast<unsigned char>(c) < 0x20) continue;
      out += c;
    }
    return out + "\"";
  };
  auto json_strings = [&](const std::vector<std::string>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + json_string(v[i]);
    return out + "]";
  };
  std::string robots = "[";
  std::size_t unicycles = 0;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const SceneRobot& r = scene.robots[i];
    if (i) robots += ",";
    robots += "{\"name\":" + json_string(r.name) + ",\"r\":" + num(r.radius, 6) +
              ",\"gx\":" + num(r.goal_x, 6) + ",\"gy\":" + num(r.goal_y, 6) + ",\"color\":\"" +
              color(i) + "\"";
    // The heading's place in a frame, after the 3 + 2m leading entries.
    if (r.unicycle) robots += ",\"h\":" + std::to_string(3 + 2 * scene.robots.size() + unicycles++);
    robots += "}";
  }
  robots += "]";

  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>" + xml_escape(scene.title) + "</title>\n";
  h += "<style>body{font-family:sans-serif;margin:16px;background:#fff}"
       "#view{border:1px solid #999;background:#fafafa}"
       "#controls{margin:8px 0}#status{font-family:monospace}</style>\n";
  h += "</head>\n<body>\n<h1 style=\"font-size:18px\">" + xml_escape(scene.title) + "</h1>\n";
  h += "<svg id=\"view\" xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"" +
       num(800 * (box.y1 - box.y0) / (box.x1 - box.x0), 1) + "\" viewBox=\"" + num(box.x0) + " " +
       num(-box.y1) + " " + num(box.x1 - box.x0) + " " + num(box.y1 - box.y0) + "\"></svg>\n";
  h += "<div id=\"controls\"><button id=\"play\">Pause</button> "
       "<input id=\"slider\" type=\"range\" min=\"0\" max=\"" +
       std::to_string(frames.empty() ? 0 : frames.size() - 1) +
       "\" value=\"0\" style=\"width:600px\"> <span id=\"status\"></span></div>\n";
  h += "<script>\n\"use strict\";\n";
  if (scene.rectangle) {
    h += "const WS={x:" + num(0.5 * (scene.x0 + scene.x1), 6) +
         ",y:" + num(0.5 * (scene.y0 + scene.y1), 6) +
         ",r:" + num(0.5 * std::max(scene.x1 - scene.x0, scene.y1 - scene.y0), 6) +
         ",x0:" + num(scene.x0, 6) + ",y0:" + num(scene.y0, 6) + ",x1:" + num(scene.x1, 6) +
         ",y1:" + num(scene.y1, 6) + "};\n";
  } else {
    h += "const WS={x:" + num(scene.workspace_x, 6) + ",y:" + num(scene.workspace_y, 6) +
         ",r:" + num(scene.workspace_radius, 6) + "};\n";
  }
  h += "const ROBOTS=" + robots + ";\n";
  h += "const STATES=" + json_strings(states) + ";\n";
  h += "const ACTIVE=" + json_strings(actives) + ";\n";
  h += "const FRAMES=" + data + ";\n";
  h += R"JS(const NS="http://www.w3.org/2000/svg";
const view=document.getElementById("view");
function el(name,attrs){const e=document.createElementNS(NS,name);for(const k in attrs)e.setAttribute(k,attrs[k]);view.appendChild(e);return e;}
const span=Math.max(WS.r*0.004,0.002);
)JS";
  if (scene.rectangle) {
    h += "el(\"rect\",{x:WS.x0,y:-WS.y1,width:WS.x1-WS.x0,height:WS.y1-WS.y0,fill:\"none\","
         "stroke:\"black\",\"stroke-width\":span});\n";
  } else {
    h += "el(\"circle\",{cx:WS.x,cy:-WS.y,r:WS.r,fill:\"none\",stroke:\"black\",\"stroke-width\":"
         "span});\n";
  }
  // Regions and obstacles, only when the spec has them (the paper's page is unchanged).
  for (const SceneRegion& g : scene.regions) {
    const std::string style =
        ",fill:\"#f2e394\",\"fill-opacity\":0.35,stroke:\"#b59a00\",\"stroke-width\":span}";
    if (g.polygon) {
      std::string pts;
      for (std::size_t i = 0; i + 1 < g.vertices.size(); i += 2)
        pts += (i ? " " : "") + num(g.vertices[i], 6) + "," + num(-g.vertices[i + 1], 6);
      h += "el(\"polygon\",{points:\"" + pts + "\"" + style + ");\n";
    } else {
      h += "el(\"circle\",{cx:" + num(g.x, 6) + ",cy:" + num(-g.y, 6) + ",r:" + num(g.radius, 6) +
           style + ");\n";
    }
    // Its name at the centre (the polygon's centroid), as in figure.svg.
    h += "el(\"text\",{x:" + num(g.x, 6) + ",y:" + num(-g.y, 6) +
         ",\"font-size\":12*span,\"text-anchor\":\"middle\",fill:\"#7a6700\"}).textContent=" +
         json_string(g.name) + ";\n";
  }
  for (const SceneObstacle& o : scene.obstacles) {
    h += "el(\"circle\",{cx:" + num(o.x, 6) + ",cy:" + num(-o.y, 6) + ",r:" + num(o.radius, 6) +
         ",fill:\"#888\",stroke:\"#444\",\"stroke-width\":span});\n";
  }
  h += R"JS(const trails=[],disks=[],labels=[];
ROBOTS.forEach((r,i)=>{
  el("circle",{cx:r.gx,cy:-r.gy,r:r.r,fill:"none",stroke:r.color,"stroke-width":span,"stroke-dasharray":(3*span)+","+(2*span)});
  trails.push(el("polyline",{fill:"none",stroke:r.color,"stroke-width":span,opacity:0.6,points:""}));
  disks.push(el("circle",{r:r.r,fill:r.color}));
  const t=el("text",{"font-size":r.r*1.1,"text-anchor":"middle",fill:"white"});t.textContent=r.name;labels.push(t);
});
)JS";
  // Headings only for a team with unicycles, so that other pages stay as they were.
  if (unicycles > 0)
    h += "const headings=ROBOTS.map(r=>r.h===undefined?null:el(\"line\",{stroke:\"black\","
         "\"stroke-width\":2*span}));\n";
  h += R"JS(
let k=0,playing=true;
const slider=document.getElementById("slider"),status=document.getElementById("status"),play=document.getElementById("play");
function draw(){
  if(FRAMES.length===0)return;
  const f=FRAMES[k];
  ROBOTS.forEach((r,i)=>{
    const x=f[3+2*i],y=f[4+2*i];
    disks[i].setAttribute("cx",x);disks[i].setAttribute("cy",-y);
    labels[i].setAttribute("x",x);labels[i].setAttribute("y",-y+r.r*0.4);
    let pts="";const stride=Math.max(1,Math.floor(k/300));
    for(let j=0;j<=k;j+=stride)pts+=FRAMES[j][3+2*i]+","+(-FRAMES[j][4+2*i])+" ";
    trails[i].setAttribute("points",pts+x+","+(-y));
)JS";
  if (unicycles > 0)
    h += "    if(headings[i]){const th=f[r.h],l=1.6*r.r;headings[i].setAttribute(\"x1\",x);"
         "headings[i].setAttribute(\"y1\",-y);headings[i].setAttribute(\"x2\",x+l*Math.cos(th));"
         "headings[i].setAttribute(\"y2\",-y-l*Math.sin(th));}\n";
  h += R"JS(
  });
  slider.value=k;
  status.textContent="t = "+f[0].toFixed(2)+" s   state "+STATES[f[1]]+"   active: "+(ACTIVE[f[2]]||"none");
}
slider.addEventListener("input",()=>{k=+slider.value;draw();});
play.addEventListener("click",()=>{playing=!playing;play.textContent=playing?"Pause":"Play";});
const stepPerTick=Math.max(1,Math.round(FRAMES.length/600));
setInterval(()=>{if(playing&&FRAMES.length){k=(k+stepPerTick)%FRAMES.length;draw();}},30);
draw();
)JS";
  h += "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace ltlc::pipeline
