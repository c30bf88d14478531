#ifndef pbx_base_registry_h
#define pbx_base_registry_h

#include <deal.II/base/exceptions.h>

#include <map>
#include <string>

namespace pbx
{
  /**
   * The plugins of one kind (bulk laws, microstructure types) by name. Each
   * plugin registers itself from its own .cc file, at static
   * initialization, with a one-line description and the two functions its
   * kind needs: one that declares its parameters and one that creates it.
   * Each kind keeps one instance as a function-local static, so the order
   * in which the files register does not matter.
   */
  template <typename Declarer, typename Creator>
  class Registry
  {
  public:
    struct Entry
    {
      std::string description;
      Declarer    declarer;
      Creator     creator;
    };

    /** @p kind names an entry in messages, e.g. "bulk law". */
    explicit Registry(const std::string &kind)
      : kind(kind)
    {}

    /** Register @p name; returns true (for a static initializer). */
    bool
    add(const std::string &name,
        const std::string &description,
        const Declarer    &declarer,
        const Creator     &creator)
    {
      registered[name] = {description, declarer, creator};
      return true;
    }

    /** All names, separated by '|' (for Patterns::Selection). */
    std::string
    names() const
    {
      std::string result;
      for (const auto &[name, entry] : registered)
        result += (result.empty() ? "" : "|") + name;
      return result;
    }

    /** "name: description." of every entry, for the documentation of the
     * parameter that selects one. */
    std::string
    descriptions() const
    {
      std::string result;
      for (const auto &[name, entry] : registered)
        result +=
          (result.empty() ? "" : " ") + name + ": " + entry.description + ".";
      return result;
    }

    /** The entry @p name; an error that lists the known names otherwise. */
    const Entry &
    get(const std::string &name) const
    {
      const auto it = registered.find(name);
      AssertThrow(it != registered.end(),
                  dealii::ExcMessage("Unknown " + kind + " <" + name +
                                     ">; known: " + names() + "."));
      return it->second;
    }

    const std::map<std::string, Entry> &
    entries() const
    {
      return registered;
    }

  private:
    std::string                  kind;
    std::map<std::string, Entry> registered;
  };
} // namespace pbx

#endif
