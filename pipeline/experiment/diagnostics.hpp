#pragma once
// Problems found in an experiment, each with the JSON pointer of the offending value and the
// reason, collected so that the user sees all of them at once.
#include <stdexcept>
#include <string>
#include <vector>

namespace gsx::experiment {

struct Diagnostic {
  std::string path;  // JSON pointer, e.g. "/sweep/base.loading.confining_stress/2"
  std::string reason;
};

class Diagnostics {
 public:
  void add(std::string path, std::string reason);
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  // One line per problem: "<file>: <path>: <reason>".
  std::string format(const std::string& source) const;

 private:
  std::vector<Diagnostic> items_;
};

// Thrown when an experiment has problems; what() holds the formatted list.
class InvalidExperiment : public std::runtime_error {
 public:
  InvalidExperiment(const std::string& source, Diagnostics diagnostics);
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Appends one segment to a JSON pointer, escaping '~' and '/' as RFC 6901 says.
std::string pointer_append(const std::string& pointer, const std::string& segment);

}  // namespace gsx::experiment
