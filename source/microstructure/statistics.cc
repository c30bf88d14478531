#include <pbx/microstructure/gray_image.h>
#include <pbx/microstructure/mesh_samples.h>
#include <pbx/microstructure/statistics.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace pbx
{
  namespace Microstructure
  {
    Statistics
    measure_statistics(const Microstructure &m,
                       const double          side_length,
                       const double          element_size,
                       const double          bin_width)
    {
      const MeshSamples  samples(side_length, element_size);
      const unsigned int n = samples.n_squares_per_side();
      Statistics         s;
      s.side_length  = side_length;
      s.element_size = samples.element_size();
      s.request      = m.request();

      struct GrainData
      {
        std::size_t count = 0;
        bool        left = false, right = false, bottom = false, top = false;
      };
      std::map<int, GrainData> grains;
      std::size_t              n_grain = 0;
      for (std::size_t k = 0; k < samples.size(); ++k)
        {
          const auto &p = samples.points()[k];
          if (m.phase_at(p[0], p[1]) == grain)
            ++n_grain;
          const int label = m.grain_at(p[0], p[1]);
          if (label < 0)
            continue;
          GrainData &g = grains[label];
          ++g.count;
          const auto square = samples.square_of(k);
          g.left |= (square[0] == 0);
          g.right |= (square[0] == n - 1);
          g.bottom |= (square[1] == 0);
          g.top |= (square[1] == n - 1);
        }
      s.volume_fraction = static_cast<double>(n_grain) / samples.size();
      s.grain_count     = grains.size();

      double sum = 0, sum2 = 0;
      for (const auto &entry : grains)
        {
          const GrainData &g = entry.second;
          if (g.left != g.right || g.bottom != g.top)
            continue;
          const double d =
            std::sqrt(4 * g.count * samples.triangle_area() / M_PI);
          s.diameters.push_back(d);
          sum += d;
          sum2 += d * d;
        }
      std::sort(s.diameters.begin(), s.diameters.end());
      s.interior_grain_count = s.diameters.size();
      if (!s.diameters.empty())
        {
          const double k  = s.diameters.size();
          s.diameter_mean = sum / k;
          s.diameter_sd =
            (k > 1 ?
               std::sqrt(std::max(0.0, (sum2 - sum * sum / k) / (k - 1))) :
               0.0);
        }

      const double largest = (s.diameters.empty() ? 0 : s.diameters.back());
      double       w       = bin_width;
      if (w <= 0)
        {
          w = 2 * s.element_size;
          while (largest / w >= 40)
            w *= 2;
        }
      s.histogram_bin_width = w;
      s.histogram.assign(static_cast<unsigned int>(largest / w) + 1, 0);
      for (const double d : s.diameters)
        ++s.histogram[static_cast<unsigned int>(d / w)];
      return s;
    }

    void
    write_statistics_csv(const Statistics &s, const std::string &filename)
    {
      std::ofstream out(filename);
      AssertThrow(out.good(),
                  dealii::ExcMessage("Cannot write <" + filename +
                                     ">: check that its folder exists and is "
                                     "writable."));
      out << std::setprecision(8);
      // n/a where nothing was asked for (an image kept as it is, a list of
      // circles): the request holds NaN there
      const auto requested = [](const double x) {
        std::ostringstream s;
        s << std::setprecision(8) << x;
        return std::isnan(x) ? std::string("n/a") : s.str();
      };
      out << "key,value\n"
          << "volume_fraction," << s.volume_fraction << '\n'
          << "grain_count," << s.grain_count << '\n'
          << "diameter_mean," << s.diameter_mean << '\n'
          << "diameter_sd," << s.diameter_sd << '\n'
          << "interior_grain_count," << s.interior_grain_count << '\n'
          << "side_length," << s.side_length << '\n'
          << "element_size," << s.element_size << '\n'
          << "requested_volume_fraction,"
          << requested(s.request.volume_fraction) << '\n'
          << "requested_diameter_mean," << requested(s.request.diameter_mean)
          << '\n'
          << "requested_diameter_sd," << requested(s.request.diameter_sd)
          << '\n'
          << "histogram_bin_width," << s.histogram_bin_width << '\n'
          << "histogram_bins," << s.histogram.size() << '\n';
      for (unsigned int k = 0; k < s.histogram.size(); ++k)
        out << "histogram_" << k << "_low," << k * s.histogram_bin_width << '\n'
            << "histogram_" << k << "_high," << (k + 1) * s.histogram_bin_width
            << '\n'
            << "histogram_" << k << "_count," << s.histogram[k] << '\n';
      out.close();
      AssertThrow(!out.fail(),
                  dealii::ExcMessage("Writing <" + filename + "> failed."));
    }

    void
    print_statistics(const Statistics &s, std::ostream &out)
    {
      const auto show = [&out](const std::string &what,
                               const double       measured,
                               const double       requested,
                               const double       unit,
                               const std::string &unit_name) {
        out << "  " << std::left << std::setw(18) << what << std::right
            << std::setw(10) << measured / unit << unit_name;
        if (std::isfinite(requested))
          out << "   (requested " << requested / unit << unit_name << ")";
        out << '\n';
      };
      out << "Microstructure on the " << s.element_size * 1e6 << " um mesh:\n";
      show("volume fraction",
           s.volume_fraction,
           s.request.volume_fraction,
           1,
           "");
      out << "  " << std::left << std::setw(18) << "grains" << std::right
          << std::setw(10) << s.grain_count << " (" << s.interior_grain_count
          << " not cut by the sides)\n";
      show("diameter mean",
           s.diameter_mean,
           s.request.diameter_mean,
           1e-6,
           " um");
      show("diameter SD", s.diameter_sd, s.request.diameter_sd, 1e-6, " um");
    }

    void
    write_phase_png(const Microstructure &m,
                    const double          side_length,
                    const unsigned int    pixels,
                    const std::string    &filename)
    {
      AssertThrow(pixels > 0,
                  dealii::ExcMessage("write_phase_png: the image needs at "
                                     "least one pixel."));
      GrayImage image;
      image.width  = pixels;
      image.height = pixels;
      image.pixels.resize(std::size_t(pixels) * pixels);
      const double d = side_length / pixels;
      for (unsigned int r = 0; r < pixels; ++r)
        for (unsigned int c = 0; c < pixels; ++c)
          image.pixels[std::size_t(r) * pixels + c] =
            (m.phase_at((c + 0.5) * d, side_length - (r + 0.5) * d) == grain ?
               255 :
               0);
      image.write_png(filename);
    }
  } // namespace Microstructure
} // namespace pbx
