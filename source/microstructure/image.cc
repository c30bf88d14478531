#include <pbx/microstructure/image.h>
#include <pbx/microstructure/mesh_samples.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pbx
{
  namespace Microstructure
  {
    namespace
    {
      /** Stands for "no feature" in the distance transform. */
      constexpr double far = 1e30;

      /**
       * One-dimensional squared Euclidean distance transform (lower
       * envelope of parabolas) of @p f with sample spacing @p spacing:
       * d[q] = min_p ((q - p) spacing)^2 + f[p].
       */
      void
      distance_transform_1d(const std::vector<double> &f,
                            const double               spacing,
                            std::vector<double>       &d,
                            std::vector<int>          &v,
                            std::vector<double>       &z)
      {
        const int n = f.size();
        d.resize(n);
        v.resize(n);
        z.resize(n + 1);
        const double s2 = spacing * spacing;
        int          k  = 0;
        v[0]            = 0;
        z[0]            = -far;
        z[1]            = far;
        for (int q = 1; q < n; ++q)
          {
            double s;
            for (;;)
              {
                const int p = v[k];
                s           = ((f[q] + s2 * q * q) - (f[p] + s2 * p * p)) /
                    (2 * s2 * (q - p));
                if (s <= z[k] && k > 0)
                  --k;
                else
                  break;
              }
            if (s <= z[k])
              {
                // k == 0 and the new parabola is lower everywhere.
                v[0] = q;
                z[1] = far;
                continue;
              }
            ++k;
            v[k]     = q;
            z[k]     = s;
            z[k + 1] = far;
          }
        k = 0;
        for (int q = 0; q < n; ++q)
          {
            while (z[k + 1] < q)
              ++k;
            const double dq = spacing * (q - v[k]);
            d[q]            = dq * dq + f[v[k]];
          }
      }

      /**
       * Euclidean distance (m) from every pixel to the nearest pixel with
       * feature[i] != 0, for pixels of size dx x dy (m).
       */
      std::vector<double>
      distance_to(const std::vector<std::uint8_t> &feature,
                  const unsigned int               width,
                  const unsigned int               height,
                  const double                     dx,
                  const double                     dy)
      {
        std::vector<double> g(feature.size());
        std::vector<double> line, out, z;
        std::vector<int>    v;
        // The parabola positions are in units of the spacing, so the
        // transform works in pixel index space scaled by dx and dy.
        for (unsigned int r = 0; r < height; ++r)
          {
            line.assign(width, far);
            for (unsigned int c = 0; c < width; ++c)
              if (feature[std::size_t(r) * width + c])
                line[c] = 0;
            distance_transform_1d(line, dx, out, v, z);
            for (unsigned int c = 0; c < width; ++c)
              g[std::size_t(r) * width + c] = out[c];
          }
        for (unsigned int c = 0; c < width; ++c)
          {
            line.resize(height);
            for (unsigned int r = 0; r < height; ++r)
              line[r] = g[std::size_t(r) * width + c];
            distance_transform_1d(line, dy, out, v, z);
            for (unsigned int r = 0; r < height; ++r)
              g[std::size_t(r) * width + c] = std::sqrt(out[r]);
          }
        return g;
      }
      /** Separable binomial filter (1 4 6 4 1) / 16, edges clamped. */
      void
      smooth(std::vector<double> &f,
             const unsigned int   width,
             const unsigned int   height)
      {
        const double w[5] = {1. / 16, 4. / 16, 6. / 16, 4. / 16, 1. / 16};
        std::vector<double> g(f.size());
        for (unsigned int r = 0; r < height; ++r)
          for (unsigned int c = 0; c < width; ++c)
            {
              double sum = 0;
              for (int k = -2; k <= 2; ++k)
                {
                  const long cc =
                    std::clamp<long>(long(c) + k, 0, long(width) - 1);
                  sum += w[k + 2] * f[std::size_t(r) * width + cc];
                }
              g[std::size_t(r) * width + c] = sum;
            }
        for (unsigned int r = 0; r < height; ++r)
          for (unsigned int c = 0; c < width; ++c)
            {
              double sum = 0;
              for (int k = -2; k <= 2; ++k)
                {
                  const long rr =
                    std::clamp<long>(long(r) + k, 0, long(height) - 1);
                  sum += w[k + 2] * g[std::size_t(rr) * width + c];
                }
              f[std::size_t(r) * width + c] = sum;
            }
      }
    } // namespace

    Image::Image(dealii::ParameterHandler &prm, const double side_length)
      : name("Microstructure/image")
      , side_length(side_length)
    {
      const std::string file = prm.get("File");
      AssertThrow(!file.empty(),
                  dealii::ExcMessage(
                    name + ": no File given; set it to a PNG or PGM image."));
      const std::string t = prm.get("Threshold");
      double            threshold;
      if (t == "auto")
        threshold = -1;
      else
        {
          try
            {
              threshold = dealii::Utilities::string_to_double(t);
            }
          catch (...)
            {
              threshold = -2;
            }
          AssertThrow(threshold >= 0 && threshold <= 1,
                      dealii::ExcMessage(
                        name + ": Threshold <" + t +
                        "> is neither 'auto' nor a number in [0, 1] (a "
                        "fraction of the gray range, 0.5 = mid gray)."));
        }
      const GrayImage image = GrayImage::read(file);
      name += " <" + file + ">";
      build(image,
            threshold,
            prm.get("Grain side") == "bright",
            prm.get_double("Volume fraction"),
            prm.get_double("Mesh element size"));
    }

    Image::Image(const GrayImage   &image,
                 const double       side_length,
                 const double       threshold,
                 const bool         grain_is_bright,
                 const double       target_volume_fraction,
                 const double       element_size,
                 const std::string &name)
      : name(name)
      , side_length(side_length)
    {
      build(image,
            threshold,
            grain_is_bright,
            target_volume_fraction,
            element_size);
    }

    void
    Image::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("File",
                        "",
                        dealii::Patterns::FileName(),
                        "Image of the microstructure: PNG (gray or RGB, 8 or "
                        "16 bit) or PGM, stretched over the square with its "
                        "top row at y = L. A relative path is relative to "
                        "the working directory. Units: none.");
      prm.declare_entry(
        "Threshold",
        "auto",
        dealii::Patterns::Anything(),
        "Gray value separating grain from binder, as a fraction of the gray "
        "range in [0, 1] (0.5 = mid gray), or 'auto' for Otsu's method. "
        "Units: none.");
      prm.declare_entry("Grain side",
                        "bright",
                        dealii::Patterns::Selection("bright|dark"),
                        "Whether pixels brighter ('bright') or darker "
                        "('dark') than the threshold are grain. Units: "
                        "none.");
      prm.declare_entry(
        "Volume fraction",
        "-1",
        dealii::Patterns::Double(-1, 1),
        "Target grain volume fraction, reached by dilating or eroding the "
        "grain pixels and measured on the mesh of element size 'Mesh "
        "element size'; -1 keeps the image as it is. Units: none.");
      prm.declare_entry(
        "Mesh element size",
        "3e-5",
        dealii::Patterns::Double(1e-9),
        "Element size h of the crossed-triangle mesh on which the target "
        "volume fraction is measured. pbx-cfem sets it to Geometry/Element "
        "size; it matters only when the microstructure is built on its own. "
        "Units: m.");
    }

    unsigned int
    Image::otsu_threshold(const GrayImage &image)
    {
      std::vector<double> histogram(256, 0);
      for (const auto p : image.pixels)
        histogram[p] += 1;
      const double n     = image.pixels.size();
      double       total = 0;
      for (unsigned int k = 0; k < 256; ++k)
        total += k * histogram[k];
      // Between-class variance for classes [0, k] and [k + 1, 255]; the
      // threshold is the middle of the range of k where it is largest.
      double       w0 = 0, sum0 = 0, best = -1;
      unsigned int first = 0, last = 0;
      for (unsigned int k = 0; k < 255; ++k)
        {
          w0 += histogram[k];
          sum0 += k * histogram[k];
          const double w1 = n - w0;
          if (w0 == 0 || w1 == 0)
            continue;
          const double m0       = sum0 / w0;
          const double m1       = (total - sum0) / w1;
          const double variance = w0 * w1 * (m0 - m1) * (m0 - m1);
          if (variance > best * (1 + 1e-12))
            {
              best  = variance;
              first = last = k;
            }
          else if (variance >= best * (1 - 1e-12))
            last = k;
        }
      return (first + last) / 2;
    }

    void
    Image::build(const GrayImage &image,
                 const double     threshold,
                 const bool       grain_is_bright,
                 const double     target_volume_fraction,
                 const double     element_size)
    {
      AssertThrow(side_length > 0,
                  dealii::ExcMessage(name +
                                     ": the side length must be positive."));
      AssertThrow(image.width > 0 && image.height > 0 &&
                    image.pixels.size() ==
                      std::size_t(image.width) * image.height,
                  dealii::ExcMessage(name + ": the image has no pixels."));
      AssertThrow(target_volume_fraction == -1 ||
                    (target_volume_fraction > 0 && target_volume_fraction < 1),
                  dealii::ExcMessage(
                    name + ": Volume fraction must lie strictly between 0 "
                           "and 1, or be -1 to keep the image's fraction."));
      width     = image.width;
      height    = image.height;
      bright    = grain_is_bright;
      automatic = (threshold < 0);
      target    = target_volume_fraction;
      // A pixel is grain when its gray value is above (bright) or below
      // (dark) the threshold; Otsu's threshold is the top of the dark class.
      if (automatic)
        {
          const auto [darkest, brightest] =
            std::minmax_element(image.pixels.begin(), image.pixels.end());
          AssertThrow(*darkest != *brightest,
                      dealii::ExcMessage(
                        name + ": the image has a single gray value (" +
                        std::to_string(int(*darkest)) + " of 255 in all " +
                        std::to_string(image.pixels.size()) +
                        " pixels), so it shows no grains and Threshold = "
                        "auto has nothing to separate. Give an image of the "
                        "microstructure."));
        }
      threshold_value =
        (automatic ? otsu_threshold(image) + 0.5 : threshold * 255);
      is_grain.resize(image.pixels.size());
      for (std::size_t i = 0; i < is_grain.size(); ++i)
        is_grain[i] = (bright ? image.pixels[i] > threshold_value :
                                image.pixels[i] < threshold_value);
      original_fraction = pixel_volume_fraction();
      {
        std::ostringstream s;
        s << name << ": with the threshold at gray " << threshold_value
          << " of 255 (grain " << (bright ? "above" : "below")
          << " it) every pixel is "
          << (original_fraction > 0 ? "grain" : "binder")
          << ". Set Threshold inside the image's gray range, or check "
             "Grain side.";
        AssertThrow(original_fraction > 0 && original_fraction < 1,
                    dealii::ExcMessage(s.str()));
      }

      if (target > 0)
        {
          const double dx = side_length / width, dy = side_length / height;
          std::vector<std::uint8_t> is_binder(is_grain.size());
          for (std::size_t i = 0; i < is_grain.size(); ++i)
            is_binder[i] = !is_grain[i];
          const auto to_binder = distance_to(is_binder, width, height, dx, dy);
          const auto to_grain  = distance_to(is_grain, width, height, dx, dy);
          // Signed distance, zero half way between a grain and a binder
          // pixel: the grain dilated by t >= 0 (eroded by -t) is
          // {level <= t}. Between pixel centres the level is interpolated
          // bilinearly, so the boundary moves continuously with t.
          const double half_pixel = 0.25 * (dx + dy);
          level.resize(is_grain.size());
          for (std::size_t i = 0; i < level.size(); ++i)
            level[i] = (is_grain[i] ? -(to_binder[i] - half_pixel) :
                                      to_grain[i] - half_pixel);

          // Half of a light binomial smoothing (about one pixel wide) makes
          // the level depend on the local shape of the pixel boundary, so
          // that few mesh samples share a level and the target can be hit;
          // with half, binder or grain layers one pixel thick keep their
          // sign.
          std::vector<double> smoothed = level;
          smooth(smoothed, width, height);
          for (std::size_t i = 0; i < level.size(); ++i)
            level[i] = 0.5 * (level[i] + smoothed[i]);

          const MeshSamples   samples(side_length, element_size);
          std::vector<double> sampled;
          sampled.reserve(samples.size());
          for (const auto &p : samples.points())
            sampled.push_back(interpolated_level(p[0], p[1]));
          std::sort(sampled.begin(), sampled.end());
          const long n      = sampled.size();
          const long wanted = std::lround(target * n);
          // Pick the level between two distinct sampled values closest to
          // the wanted count.
          double t     = 0;
          bool   found = false;
          for (long offset = 0; offset <= n && !found; ++offset)
            for (const long k : {wanted - offset, wanted + offset})
              {
                if (k < 1 || k >= n)
                  continue;
                if (sampled[k - 1] < sampled[k] && sampled[k - 1] < far / 2)
                  {
                    t     = 0.5 * (sampled[k - 1] + std::min(sampled[k], far));
                    found = true;
                    break;
                  }
              }
          AssertThrow(found,
                      dealii::ExcMessage(
                        name + ": cannot change the volume fraction to " +
                        std::to_string(target) +
                        " by dilation or erosion: the image has no grain "
                        "or no binder pixels."));
          radius = t;
          for (std::size_t i = 0; i < level.size(); ++i)
            is_grain[i] = (level[i] <= t);
        }

      // 4-connected components, numbered in raster order.
      labels.assign(is_grain.size(), -1);
      n_labels = 0;
      std::vector<std::size_t> stack;
      for (std::size_t start = 0; start < is_grain.size(); ++start)
        {
          if (!is_grain[start] || labels[start] >= 0)
            continue;
          const int label = n_labels++;
          labels[start]   = label;
          stack.assign(1, start);
          while (!stack.empty())
            {
              const std::size_t i = stack.back();
              stack.pop_back();
              const unsigned int r = i / width, c = i % width;
              const auto         visit = [&](const std::size_t j) {
                if (is_grain[j] && labels[j] < 0)
                  {
                    labels[j] = label;
                    stack.push_back(j);
                  }
              };
              if (c > 0)
                visit(i - 1);
              if (c + 1 < width)
                visit(i + 1);
              if (r > 0)
                visit(i - width);
              if (r + 1 < height)
                visit(i + width);
            }
        }
    }

    double
    Image::pixel_volume_fraction() const
    {
      std::size_t n = 0;
      for (const auto g : is_grain)
        n += g;
      return static_cast<double>(n) / is_grain.size();
    }

    std::size_t
    Image::pixel_of(const double x, const double y) const
    {
      const long c =
        std::clamp<long>(static_cast<long>(std::floor(x / side_length * width)),
                         0,
                         width - 1);
      const long r = std::clamp<long>(
        static_cast<long>(std::floor((side_length - y) / side_length * height)),
        0,
        height - 1);
      return std::size_t(r) * width + c;
    }

    double
    Image::interpolated_level(const double x, const double y) const
    {
      const double u = std::clamp(x / side_length * width - 0.5,
                                  0.0,
                                  static_cast<double>(width - 1));
      const double v =
        std::clamp((side_length - y) / side_length * height - 0.5,
                   0.0,
                   static_cast<double>(height - 1));
      const unsigned int c0 = std::min<unsigned int>(u, width - 1);
      const unsigned int r0 = std::min<unsigned int>(v, height - 1);
      const unsigned int c1 = std::min(c0 + 1, width - 1);
      const unsigned int r1 = std::min(r0 + 1, height - 1);
      const double       a = u - c0, b = v - r0;
      const auto at = [this](const unsigned int r, const unsigned int c) {
        return level[std::size_t(r) * width + c];
      };
      return (1 - b) * ((1 - a) * at(r0, c0) + a * at(r0, c1)) +
             b * ((1 - a) * at(r1, c0) + a * at(r1, c1));
    }

    Phase
    Image::phase_at(const double x, const double y) const
    {
      if (level.empty())
        return is_grain[pixel_of(x, y)] ? grain : binder;
      return interpolated_level(x, y) <= radius ? grain : binder;
    }

    int
    Image::grain_at(const double x, const double y) const
    {
      if (level.empty())
        return labels[pixel_of(x, y)];
      if (interpolated_level(x, y) > radius)
        return -1;
      // The label of the nearest grain pixel among the four the level was
      // interpolated from (one of them is grain).
      const int own = labels[pixel_of(x, y)];
      if (own >= 0)
        return own;
      const double u    = x / side_length * width - 0.5;
      const double v    = (side_length - y) / side_length * height - 0.5;
      int          best = -1;
      double       best_distance = 1e300;
      for (const int dc : {0, 1})
        for (const int dr : {0, 1})
          {
            const long c =
              std::clamp<long>(long(std::floor(u)) + dc, 0, width - 1);
            const long r =
              std::clamp<long>(long(std::floor(v)) + dr, 0, height - 1);
            const int    l = labels[std::size_t(r) * width + c];
            const double d = (c - u) * (c - u) + (r - v) * (r - v);
            if (l >= 0 && d < best_distance)
              {
                best          = l;
                best_distance = d;
              }
          }
      return best;
    }

    Request
    Image::request() const
    {
      Request r;
      if (target > 0)
        r.volume_fraction = target;
      return r;
    }

    std::string
    Image::description() const
    {
      std::ostringstream s;
      s << name << ": " << width << " x " << height << " pixels, "
        << (bright ? "bright" : "dark") << " grain, threshold "
        << threshold_value << (automatic ? " (Otsu)" : "")
        << ", pixel volume fraction " << original_fraction;
      if (target > 0)
        s << ", " << (radius >= 0 ? "dilated" : "eroded") << " by "
          << std::abs(radius) * 1e6 << " um to " << pixel_volume_fraction();
      s << ", " << n_labels << " grains";
      return s.str();
    }

    PBX_REGISTER_MICROSTRUCTURE(
      Image,
      "image",
      "phases from a PNG or PGM picture by a gray-value threshold")
  } // namespace Microstructure
} // namespace pbx
