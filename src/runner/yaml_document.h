// Reading one YAML document from a file's text, for the scenario and sweep
// parsers: the text is checked first (UTF-8, no NUL), yaml-cpp reads the first
// document, and a second document is an error. yaml-cpp 0.7 (Debian 12) loops
// forever in YAML::LoadAll on some malformed input (a stream starting with a
// ',' : yaml-cpp issue 1040, fixed upstream after 0.8), so the documents are
// counted with a bounded event parse instead.
#ifndef KUBIR_RUNNER_YAML_DOCUMENT_H_
#define KUBIR_RUNNER_YAML_DOCUMENT_H_

#include <yaml-cpp/yaml.h>

#include <string>

namespace kubir {

// The first document of `text` (a null node when there is none or it is
// empty: the caller names that error). Throws kubir::Error naming `origin`
// and the line: a NUL byte (or a value with a NUL escape), invalid UTF-8, YAML
// that does not parse, a value that contains itself (an alias inside its own
// anchor), nesting past 64 levels or aliases multiplying the document past 100
// 000 values, or a second document after a non-empty first ("a second YAML
// document: `what` holds one", e.g. what = "a scenario file").
YAML::Node LoadYamlDocument(const std::string& text, const std::string& origin,
                            const std::string& what);

// The check LoadYamlDocument makes first: UTF-8 without NUL bytes (YAML's own
// rule; a NUL would end the C strings the values are read from).
void CheckText(const std::string& text, const std::string& origin);

}  // namespace kubir

#endif  // KUBIR_RUNNER_YAML_DOCUMENT_H_
