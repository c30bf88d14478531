#include <pbx/base/parameter_file.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace pbx
{
  std::string
  message_of(const dealii::ExceptionBase &e)
  {
    std::ostringstream info;
    e.print_info(info);
    std::string text = info.str();
    text.erase(0, text.find_first_not_of(" \n"));
    text.erase(text.find_last_not_of(" \n") + 1);
    return text;
  }

  std::string
  collapse_white_space(const std::string &s)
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

  namespace
  {
    constexpr unsigned int maximum_include_depth = 16;

    /** @p action(line number, line) for every line of parameter text, its
     * comment cut off and its white space collapsed; blank lines left out. */
    template <typename Action>
    void
    for_each_line(const std::string &text, const Action &action)
    {
      std::istringstream in(text);
      std::string        line;
      unsigned int       number = 0;
      while (std::getline(in, line))
        {
          ++number;
          const auto hash = line.find('#');
          if (hash != std::string::npos)
            line.erase(hash);
          line = collapse_white_space(line);
          if (!line.empty())
            action(number, line);
        }
    }

    bool
    starts_with_word(const std::string &line, const std::string &word)
    {
      return line.rfind(word + " ", 0) == 0;
    }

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
      for_each_line(text,
                    [&](const unsigned int number, const std::string &line) {
                      if (starts_with_word(line, "include") ||
                          starts_with_word(line, "INCLUDE"))
                        result.emplace_back(number, line.substr(8));
                    });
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
    bool any = false;
    for_each_line(text, [&](const unsigned int, const std::string &line) {
      for (const char *word : {"set", "SET", "include", "INCLUDE"})
        any = any || starts_with_word(line, word);
    });
    return any;
  }

  namespace
  {
    /** A "set" line: the entry's path "A/B/Entry", the file and the line.
     */
    struct Setting
    {
      std::string  path;
      std::string  file;
      unsigned int line;
    };

    /**
     * Append every "set" line of parameter text @p text (of file @p file)
     * to @p settings, inside the subsections @p sections, following its
     * `include` lines as the parser does (the included file's entries at
     * the point of the include; files that cannot be read, and chains
     * deeper than maximum_include_depth, are left out: reading the file
     * has refused those already).
     */
    void
    collect_settings(const std::string       &text,
                     const std::string       &file,
                     std::vector<std::string> sections,
                     const unsigned int       depth,
                     std::vector<Setting>    &settings)
    {
      for_each_line(text,
                    [&](const unsigned int number, const std::string &line) {
                      if (starts_with_word(line, "subsection"))
                        sections.push_back(line.substr(11));
                      else if (line == "end" && !sections.empty())
                        sections.pop_back();
                      else if (starts_with_word(line, "set"))
                        {
                          const auto  equal = line.find('=');
                          std::string path;
                          for (const std::string &section : sections)
                            path += section + "/";
                          settings.push_back(
                            {path + collapse_white_space(
                                      line.substr(4,
                                                  equal == std::string::npos ?
                                                    std::string::npos :
                                                    equal - 4)),
                             file,
                             number});
                        }
                      else if ((starts_with_word(line, "include") ||
                                starts_with_word(line, "INCLUDE")) &&
                               depth + 1 < maximum_include_depth)
                        {
                          const std::string name = line.substr(8);
                          std::ifstream     in(name);
                          if (!in)
                            return;
                          std::ostringstream included;
                          included << in.rdbuf();
                          collect_settings(included.str(),
                                           name,
                                           sections,
                                           depth + 1,
                                           settings);
                        }
                    });
    }

    /** Every "set" line of parameter text, includes followed. */
    std::vector<Setting>
    settings_of(const std::string &text, const std::string &file = "")
    {
      std::vector<Setting> settings;
      collect_settings(text, file, {}, 0, settings);
      return settings;
    }
  } // namespace

  std::string
  where_set(const std::string &message,
            const std::string &declared,
            const std::string &text,
            const std::string &file)
  {
    const std::string flat = collapse_white_space(message);
    // The declared path the message names first (the longer one where two
    // start at the same place).
    std::string named;
    std::size_t first = std::string::npos;
    for (const Setting &setting : settings_of(declared))
      {
        const std::string &path  = setting.path;
        const auto         slash = path.rfind('/');
        const std::string  colon_form =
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
    // The last line that sets it is the one that holds (in the file or in
    // one it includes).
    const std::vector<Setting> settings = settings_of(text, file);
    const Setting             *last     = nullptr;
    for (const Setting &setting : settings)
      if (setting.path == named)
        last = &setting;
    if (last != nullptr)
      return "(" + named + " is set on line " + std::to_string(last->line) +
             " of " + last->file + ".)";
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

  std::string
  exact_string(const double x)
  {
    for (int digits = 1;; ++digits)
      {
        std::ostringstream out;
        out.precision(digits);
        out << x;
        // 17 significant digits always read back (IEEE double)
        if (digits >= 17 || std::strtod(out.str().c_str(), nullptr) == x)
          return out.str();
      }
  }
} // namespace pbx
