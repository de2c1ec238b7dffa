// Corners an editor filled with a flat colour: levelling a photo by rotating it leaves a thin
// triangle of white, black or another flat grey at each corner. Those pixels are outside the
// picture: neither background nor pile, and a pile reaching one reaches the picture's edge.
#pragma once

#include <opencv2/core.hpp>

namespace repose {

struct FilledCorners {
  cv::Mat outside;  // CV_8U: 255 on the filled corners and a margin beside them, else 0
  int count = 0;    // corners found filled (0: outside is all 0)
  bool is_outside(int i, int j) const { return count > 0 && outside.at<uchar>(i, j) != 0; }
};

// A corner is filled when the grey of its corner (the median of its 3 x 3 pixels) runs along
// both edges that meet there, at least 2 px each and short of the next corner (2 px off that
// grey do not end a run), and the triangle the runs span holds that grey (within 10 levels)
// in 95 % of its pixels away from its long side, while at most half of those 2-4 px beyond
// that side do (else it is a flat part of the photo). The triangle is then widened by kFillMargin
// px beyond its long side, which covers the band where the editor blended the fill with the
// photo and the 5 px median of the plate search. A fill within 10 grey levels of the plate
// or background it borders is not told from them.
inline constexpr double kFillMargin = 3.0;
FilledCorners find_filled_corners(const cv::Mat& gray);

}  // namespace repose
