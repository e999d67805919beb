#pragma once
#include <libero/definition.hpp>
#include <libero/error.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace libero {

// Readers: syntax only. A malformed file gives diagnostics with file:line:col and an empty or
// partial document; they never throw on bad input.
Document readXml(const std::string& text, const std::string& path, Diagnostics& diag);
Document readYaml(const std::string& text, const std::string& path, Diagnostics& diag);
// Reads a file, choosing the reader by extension (.xml; .yaml/.yml).
Document readDocumentFile(const std::string& path, Diagnostics& diag);
// Reads the files and, recursively, every file they include (relative paths are resolved
// against the including file's folder); each file once.
std::vector<Document> readDocuments(const std::vector<std::string>& paths, Diagnostics& diag);

// Writers, for `libero convert` and Groot2 export.
void writeXml(const Document& doc, std::ostream& out);
void writeYaml(const Document& doc, std::ostream& out);

}  // namespace libero
