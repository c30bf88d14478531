#include <pbx/postprocess/curve_analysis.h>

#include <cmath>
#include <cstddef>

namespace pbx
{
  namespace Postprocess
  {
    CurveFigures
    analyse_curve(const std::vector<HistoryPoint> &curve)
    {
      CurveFigures result;
      // Compression positive; a specimen pulled apart (its nominal strain
      // negative at the end) is analysed in tension: the peak is the most
      // negative stress, and the window and the fall after it are taken
      // on -stress.
      const double sense = !curve.empty() && curve.back().strain < 0 ? -1. : 1.;
      std::size_t  i_peak = 0;
      double       peak   = 0;
      for (std::size_t i = 0; i < curve.size(); ++i)
        if (sense * curve[i].stress > peak)
          {
            result.peak = curve[i];
            peak        = sense * curve[i].stress;
            i_peak      = i;
          }
      double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
      for (std::size_t i = 0; i <= i_peak && i < curve.size(); ++i)
        {
          const auto  &p      = curve[i];
          const double stress = sense * p.stress;
          if (stress >= 0.2 * peak && stress <= 0.8 * peak)
            {
              sx += p.strain;
              sy += p.stress;
              sxx += p.strain * p.strain;
              sxy += p.strain * p.stress;
              n += 1;
            }
        }
      for (std::size_t i = i_peak + 1; i < curve.size(); ++i)
        if (peak > 0 && sense * curve[i].stress <= 0.98 * peak)
          result.peak_inside = true;
      result.prepeak_slope = n >= 2 && (n * sxx - sx * sx) > 0 ?
                               (n * sxy - sx * sy) / (n * sxx - sx * sx) :
                               std::nan("");
      return result;
    }
  } // namespace Postprocess
} // namespace pbx
