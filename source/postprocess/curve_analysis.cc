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
      std::size_t  i_peak = 0;
      for (std::size_t i = 0; i < curve.size(); ++i)
        if (curve[i].stress > result.peak.stress)
          {
            result.peak = curve[i];
            i_peak      = i;
          }
      const double peak = result.peak.stress;
      double       sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
      for (std::size_t i = 0; i <= i_peak && i < curve.size(); ++i)
        {
          const auto &p = curve[i];
          if (p.stress >= 0.2 * peak && p.stress <= 0.8 * peak)
            {
              sx += p.strain;
              sy += p.stress;
              sxx += p.strain * p.strain;
              sxy += p.strain * p.stress;
              n += 1;
            }
        }
      for (std::size_t i = i_peak + 1; i < curve.size(); ++i)
        if (peak > 0 && curve[i].stress <= 0.98 * peak)
          result.peak_inside = true;
      result.prepeak_slope = n >= 2 && (n * sxx - sx * sx) > 0 ?
                               (n * sxy - sx * sy) / (n * sxx - sx * sx) :
                               std::nan("");
      return result;
    }
  } // namespace Postprocess
} // namespace pbx
