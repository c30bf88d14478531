#include <pbx/base/parameter_file.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace pbx
{
  namespace
  {
    constexpr unsigned int maximum_include_depth = 16;

    std::string
    text_of(const std::string &name, const std::string &named_by)
    {
      std::error_code ec;
      const auto      status = std::filesystem::status(name, ec);
      AssertThrow(!std::filesystem::is_directory(status),
                  dealii::ExcMessage("<" + name + ">" + named_by +
                                     " is a folder, not a parameter file."));
      std::ifstream in(name);
      AssertThrow(in && std::filesystem::is_regular_file(status),
                  dealii::ExcMessage("Cannot open the parameter file <" + name +
                                     ">" + named_by + "."));
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    }

    /** The file names of the include lines of @p text, with their line
     * numbers, as the parser reads them. */
    std::vector<std::pair<unsigned int, std::string>>
    includes_of(const std::string &text)
    {
      std::vector<std::pair<unsigned int, std::string>> result;
      std::istringstream                                in(text);
      std::string                                       line;
      unsigned int                                      number = 0;
      while (std::getline(in, line))
        {
          ++number;
          const auto hash = line.find('#');
          if (hash != std::string::npos)
            line.erase(hash);
          const auto first = line.find_first_not_of(" \t");
          if (first == std::string::npos)
            continue;
          line.erase(0, first);
          if (line.rfind("include ", 0) != 0 && line.rfind("INCLUDE ", 0) != 0)
            continue;
          std::string file = line.substr(8);
          file.erase(0, file.find_first_not_of(" \t"));
          file.erase(file.find_last_not_of(" \t\r") + 1);
          result.emplace_back(number, file);
        }
      return result;
    }

    std::string
    identity(const std::string &name)
    {
      std::error_code ec;
      const auto      path = std::filesystem::weakly_canonical(name, ec);
      return ec ? name : path.string();
    }

    void
    check_includes(const std::string        &name,
                   const std::string        &text,
                   std::vector<std::string> &chain)
    {
      chain.push_back(identity(name));
      for (const auto &[line, file] : includes_of(text))
        {
          const std::string where =
            " (line " + std::to_string(line) + " of <" + name + ">)";
          for (const std::string &on_chain : chain)
            AssertThrow(identity(file) != on_chain,
                        dealii::ExcMessage(
                          "Line " + std::to_string(line) + " of <" + name +
                          "> includes <" + file +
                          ">, which is already being read: an include "
                          "cycle would never end."));
          AssertThrow(chain.size() < maximum_include_depth,
                      dealii::ExcMessage("Include lines nest deeper than " +
                                         std::to_string(maximum_include_depth) +
                                         " files at <" + file + ">" + where +
                                         "."));
          check_includes(file, text_of(file, where), chain);
        }
      chain.pop_back();
    }
  } // namespace

  std::string
  read_parameter_file(const std::string &name)
  {
    const std::string        text = text_of(name, "");
    std::vector<std::string> chain;
    check_includes(name, text, chain);
    return text;
  }

  bool
  sets_anything(const std::string &text)
  {
    std::istringstream in(text);
    std::string        line;
    while (std::getline(in, line))
      {
        const auto hash = line.find('#');
        if (hash != std::string::npos)
          line.erase(hash);
        std::istringstream words(line);
        std::string        word;
        while (words >> word)
          if (word == "set" || word == "SET" || word == "include" ||
              word == "INCLUDE")
            return true;
      }
    return false;
  }

  namespace
  {
    /** @p s with each run of white space one space, trimmed. */
    std::string
    collapsed(const std::string &s)
    {
      std::string result;
      bool        space = false;
      for (const char c : s)
        if (std::isspace(static_cast<unsigned char>(c)))
          space = true;
        else
          {
            if (space && !result.empty())
              result += ' ';
            result += c;
            space = false;
          }
      return result;
    }

    /** Every "set" line of parameter text as (path "A/B/Entry", line). */
    std::vector<std::pair<std::string, unsigned int>>
    settings_of(const std::string &text)
    {
      std::vector<std::pair<std::string, unsigned int>> result;
      std::vector<std::string>                          sections;
      std::istringstream                                in(text);
      std::string                                       line;
      unsigned int                                      number = 0;
      while (std::getline(in, line))
        {
          ++number;
          const auto hash = line.find('#');
          if (hash != std::string::npos)
            line.erase(hash);
          line = collapsed(line);
          if (line.rfind("subsection ", 0) == 0)
            sections.push_back(line.substr(11));
          else if (line == "end" && !sections.empty())
            sections.pop_back();
          else if (line.rfind("set ", 0) == 0)
            {
              const auto  equal = line.find('=');
              std::string name  = collapsed(
                line.substr(4,
                            equal == std::string::npos ? std::string::npos :
                                                          equal - 4));
              std::string path;
              for (const std::string &section : sections)
                path += section + "/";
              result.emplace_back(path + name, number);
            }
        }
      return result;
    }
  } // namespace

  std::string
  where_set(const std::string &message,
            const std::string &declared,
            const std::string &text,
            const std::string &file)
  {
    const std::string flat = collapsed(message);
    // The declared path the message names first (the longer one where two
    // start at the same place).
    std::string named;
    std::size_t first = std::string::npos;
    for (const auto &[path, line] : settings_of(declared))
      {
        (void)line;
        const auto        slash = path.rfind('/');
        const std::string colon_form =
          slash == std::string::npos ?
            path :
            path.substr(0, slash) + ": " + path.substr(slash + 1);
        const std::size_t at = std::min(flat.find(path), flat.find(colon_form));
        if (at != std::string::npos &&
            (at < first || (at == first && path.size() > named.size())))
          {
            first = at;
            named = path;
          }
      }
    if (named.empty())
      return "";
    for (const auto &[path, line] : settings_of(text))
      if (path == named)
        return "(" + named + " is set on line " + std::to_string(line) +
               " of " + file + ".)";
    return "(" + file + " does not set " + named + ": its default applies.)";
  }

  std::string
  shortened(const std::string &message, const std::size_t max_line)
  {
    std::istringstream in(message);
    std::string        line, result;
    bool               first = true;
    while (std::getline(in, line))
      {
        if (!first)
          result += '\n';
        first = false;
        if (line.size() > max_line)
          {
            const std::size_t keep = max_line / 2;
            line                   = line.substr(0, keep) + " [... " +
                   std::to_string(line.size() - keep - 40) +
                   " characters left out ...] " + line.substr(line.size() - 40);
          }
        result += line;
      }
    if (!message.empty() && message.back() == '\n')
      result += '\n';
    return result;
  }
} // namespace pbx
