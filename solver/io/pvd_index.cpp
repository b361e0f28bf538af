#include "solver/io/pvd_index.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "solver/io/atomic_file.hpp"
#include "solver/io/error.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string unescape(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') { o += s[i]; continue; }
    const std::size_t semi = s.find(';', i);
    const std::string ent = semi == std::string::npos ? "" : s.substr(i, semi - i + 1);
    if (ent == "&amp;") o += '&';
    else if (ent == "&lt;") o += '<';
    else if (ent == "&gt;") o += '>';
    else if (ent == "&quot;") o += '"';
    else if (ent == "&apos;") o += '\'';
    else { o += s[i]; continue; }
    i = semi;
  }
  return o;
}

// Value of attribute `name` inside one tag's text, nullopt when absent.
std::optional<std::string> attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t a = tag.find(key);
  if (a == std::string::npos) return std::nullopt;
  const std::size_t b = a + key.size();
  const std::size_t e = tag.find('"', b);
  if (e == std::string::npos) return std::nullopt;
  return unescape(tag.substr(b, e - b));
}

std::string format_time(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", t);  // round-trips exactly
  return buf;
}

const std::string run_marker = "<!-- cgcm run_id=\"";

}  // namespace

PvdIndex::Parsed PvdIndex::read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "", "cannot open the .pvd index for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find("<VTKFile") == std::string::npos || text.find("type=\"Collection\"") == std::string::npos)
    throw IoError(path, "", "not a .pvd collection (no <VTKFile type=\"Collection\">)");
  if (text.find("</VTKFile>") == std::string::npos) throw IoError(path, "", "truncated .pvd index (no </VTKFile>)");
  Parsed out;
  if (const std::size_t m = text.find(run_marker); m != std::string::npos) {
    const std::size_t b = m + run_marker.size();
    const std::size_t e = text.find('"', b);
    if (e != std::string::npos) out.run_id = unescape(text.substr(b, e - b));
  }
  for (std::size_t pos = text.find("<DataSet"); pos != std::string::npos; pos = text.find("<DataSet", pos + 1)) {
    const std::size_t end = text.find('>', pos);
    if (end == std::string::npos) throw IoError(path, "DataSet", "unterminated element");
    const std::string tag = text.substr(pos, end - pos);
    const auto t = attribute(tag, "timestep");
    const auto f = attribute(tag, "file");
    if (!t || !f) throw IoError(path, "DataSet", "element without timestep or file attribute: " + tag);
    Entry en;
    try {
      en.time = std::stod(*t);
    } catch (const std::exception&) {
      throw IoError(path, "DataSet", "timestep \"" + *t + "\" is not a number");
    }
    en.file = *f;
    if (const auto p = attribute(tag, "part")) en.part = std::atoi(p->c_str());
    out.entries.push_back(std::move(en));
  }
  return out;
}

PvdIndex::PvdIndex(fs::path path, std::string run_id, bool overwrite_foreign, bool durable)
    : path_(std::move(path)), run_id_(std::move(run_id)), durable_(durable) {
  std::error_code ec;
  if (!fs::exists(path_, ec)) return;
  std::optional<Parsed> parsed;
  std::string why;
  try {
    parsed = read(path_);
  } catch (const IoError& e) {
    why = e.what();
  }
  if (parsed && parsed->run_id && *parsed->run_id == run_id_) {
    entries_ = std::move(parsed->entries);
    return;
  }
  if (overwrite_foreign) return;
  const std::string owner = !parsed ? "it is not a readable cgcm index (" + why + ")"
                            : parsed->run_id ? "it belongs to run " + *parsed->run_id
                                             : "it has no cgcm run id";
  throw IoError(path_, "", "refusing to overwrite: " + owner + "; this run is " + run_id_ +
                               " (allow overwriting to replace it)");
}

std::string PvdIndex::relative(const fs::path& file) const {
  const fs::path base = path_.has_parent_path() ? path_.parent_path() : fs::path(".");
  const fs::path rel = fs::absolute(file).lexically_normal().lexically_relative(fs::absolute(base).lexically_normal());
  return rel.generic_string();
}

bool PvdIndex::contains(const fs::path& file) const {
  const std::string rel = relative(file);
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.file == rel; });
}

void PvdIndex::add(double time, const fs::path& file, int part) {
  Entry en{time, relative(file), part};
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return e.file == en.file && e.part == en.part; });
  if (it != entries_.end()) *it = en;
  else entries_.push_back(en);
  std::stable_sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  write();
}

void PvdIndex::drop_after(double time) {
  std::erase_if(entries_, [&](const Entry& e) { return e.time > time; });
  write();
}

void PvdIndex::write() const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << run_marker << escape(run_id_) << "\" -->\n"
    << "  <Collection>\n";
  for (const Entry& e : entries_)
    x << "    <DataSet timestep=\"" << format_time(e.time) << "\" group=\"\" part=\"" << e.part << "\" file=\""
      << escape(e.file) << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  const std::string text = x.str();
  write_atomically(path_, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw IoError(tmp, "", "cannot write the .pvd index");
  }, durable_);
}

}  // namespace cgcm::io
