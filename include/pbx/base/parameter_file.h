#ifndef pbx_base_parameter_file_h
#define pbx_base_parameter_file_h

#include <cstddef>
#include <string>

namespace dealii
{
  class ExceptionBase;
}

namespace pbx
{
  /**
   * The text of the parameter file @p name, checked before it is parsed:
   * it must be a readable regular file (not a folder), and its `include`
   * lines, followed as the parser follows them (paths relative to the
   * working folder), must name readable files and must not come back to a
   * file already on the chain (a file that includes itself would recurse
   * without end) nor go deeper than 16 files. Throws with a message that
   * names the files and the line.
   */
  std::string
  read_parameter_file(const std::string &name);

  /** @p s with each run of white space one space, and none at the ends
   * (an error message that deal.II wrapped over lines, on one line). */
  std::string
  collapse_white_space(const std::string &s);

  /** The message of a deal.II exception without the frame around it (for
   * an error that names where it comes from before passing it on). */
  std::string
  message_of(const dealii::ExceptionBase &e);

  /** Whether parameter text sets or includes anything (an empty file, or
   * one with comments only, runs the defaults). */
  bool
  sets_anything(const std::string &text);

  /**
   * @p message with every line longer than @p max_line characters cut in
   * the middle, saying how much was left out, so that an error about a huge
   * value does not echo all of it. The program's own explanations are one
   * line each and shorter than the default (the longest are about 500
   * characters): they are kept whole.
   */
  std::string
  shortened(const std::string &message, const std::size_t max_line = 1000);

  /**
   * Where an error message points into the parameter file: if @p message
   * names an entry of @p declared (parameter text as
   * ParameterHandler::print_parameters() writes it, ShortText) as
   * "Section/Entry" or "Section: Entry", the line of @p file (its text
   * @p text), or of a file it includes, that sets it (the last one, which
   * holds), as "(Time/Time step is set on line 3 of scene.prm.)", or that
   * the files do not set it; "" if the message names no entry. Of several
   * entries, the one named first.
   */
  std::string
  where_set(const std::string &message,
            const std::string &declared,
            const std::string &text,
            const std::string &file);

  /**
   * The shortest decimal text of @p x that reads back as @p x exactly, for
   * a parameter's default built from a number: std::to_string() writes six
   * decimals, so that 4.62e-6 would become "0.000005" and the program
   * would run with 5e-6.
   */
  std::string
  exact_string(const double x);
} // namespace pbx

#endif
