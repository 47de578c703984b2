#pragma once
// Sizes and colours of the exported pictures. They are made to be printed: the PNG says 200 dpi, at which an
// A4 page (landscape, 10 mm margins) is about 2130 x 1500 px, so the map's longer side aims at 1800 px and the
// text is sized in points at 200 dpi (11 pt labels are 31 px high). On screen, the same text is large but not
// absurd, and the SVG scales freely.
#include <cmath>

#include <QColor>

namespace slamr::render {

constexpr double kPrintDpi = 200.0;
constexpr double kDotsPerMetre = kPrintDpi / 0.0254;
constexpr int kTargetMapLongSidePx = 1800;
constexpr int kMaxPxPerCell = 16;  // a 5 cm cell at most 16 px: 320 px per metre, 4 cm printed per metre

constexpr double kTitlePt = 15.0;
constexpr double kLabelPt = 11.0;
constexpr double kLegendPt = 10.0;

inline int pxOfPoints(double pt) { return static_cast<int>(std::lround(pt * kPrintDpi / 72.0)); }

// Unicode coverage with accents on every Debian desktop (fonts-dejavu-core); fontconfig substitutes if absent.
inline constexpr const char* kFontFamily = "DejaVu Sans";

inline const QColor kTrajectoryColour{0, 96, 200};
inline const QColor kTagColour{200, 30, 30};
inline const QColor kTextColour{20, 20, 20};
inline const QColor kLabelBackground{255, 255, 255, 225};
inline const QColor kLabelBorder{120, 120, 120};
inline const QColor kUnknownColour{205, 205, 205};  // cells outside the grid, drawn as unknown

}  // namespace slamr::render
