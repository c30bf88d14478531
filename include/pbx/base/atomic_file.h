#ifndef pbx_base_atomic_file_h
#define pbx_base_atomic_file_h

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace pbx
{
  /**
   * Write @p text to the file @p name atomically: into name.tmp first, then
   * renamed over @p name, so that a reader (or a run killed while writing)
   * sees the old file or the new one, never a part.
   */
  inline void
  write_atomically(const std::string &name, const std::string &text)
  {
    const std::string partial = name + ".tmp";
    {
      std::ofstream out(partial);
      out << text;
      out.close();
      AssertThrow(out,
                  dealii::ExcMessage("Cannot write the file <" + partial +
                                     ">."));
    }
    std::error_code ec;
    std::filesystem::rename(partial, name, ec);
    AssertThrow(!ec,
                dealii::ExcMessage("Cannot rename <" + partial + "> to <" +
                                   name + ">: " + ec.message() + "."));
  }
} // namespace pbx

#endif
