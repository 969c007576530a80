// Synonym file readers (BADA 3.7 section 6.3).
#include "badatp/loader/synonym.hpp"

#include <algorithm>
#include <cctype>

#include "fields.hpp"

namespace badatp {
namespace {
using detail::FieldReader;
using detail::Line;
using detail::Token;
using detail::trim;
using detail::upper;

void header_dates(const std::string& t, SynonymFile& f) {
  if (auto d = detail::date_after(t, "Creation_date:"); !d.empty()) f.creation_date = d;
  if (auto d = detail::date_after(t, "Modification_date:"); !d.empty()) f.modification_date = d;
}

/// A model file stem: letters/digits followed by at least one underscore ("J2M___", "ATP__", "A306__").
bool looks_like_stem(const std::string& s) {
  if (s.size() < 2 || s.back() != '_') return false;
  std::size_t i = 0;
  while (i < s.size() && std::isalnum(static_cast<unsigned char>(s[i]))) ++i;
  if (i == 0) return false;
  for (std::size_t k = i; k < s.size(); ++k)
    if (s[k] != '_') return false;
  return true;
}

bool looks_like_code(const std::string& s) {
  if (s.empty() || s.size() > 5) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

std::string strip_underscores(std::string s) {
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

std::string join(const std::vector<Token>& t, std::size_t b, std::size_t e) {
  std::string out;
  for (std::size_t i = b; i < e; ++i) {
    if (!out.empty()) out += ' ';
    out += t[i].text;
  }
  return out;
}

/// Split at runs of two or more blanks (or tabs): the columns of a padded listing.
std::vector<Token> wide_fields(const std::string& s, int first_col) {
  std::vector<Token> out;
  std::size_t i = 0;
  auto gap_at = [&](std::size_t k) {
    return s[k] == '\t' || (s[k] == ' ' && k + 1 < s.size() && (s[k + 1] == ' ' || s[k + 1] == '\t'));
  };
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && !gap_at(j)) ++j;
    std::string text(trim(std::string_view(s).substr(i, j - i)));
    out.push_back(Token{text, first_col + static_cast<int>(i), first_col + static_cast<int>(i + text.size()) - 1});
    i = j;
  }
  return out;
}

/// Text of a data line after the line type ("CD") and before a trailing '/'.
std::string body(const std::string& t, std::size_t from) {
  std::string b = t.size() > from ? t.substr(from) : std::string();
  while (!b.empty() && (b.back() == ' ' || b.back() == '\t')) b.pop_back();
  if (!b.empty() && b.back() == '/') b.pop_back();
  return b;
}

/// The support type of a SYNONYM.LST or SYNONYM_ALL.LST line: '-' or '_' (direct support), '*' (by equivalence).
char support_type(const std::string& file, const Line& l, const Token& t) {
  const std::string& s0 = t.text;
  if (s0.size() != 1 || (s0[0] != '-' && s0[0] != '_' && s0[0] != '*'))
    throw LoadError(file, l.number, t.b, t.e, "support type", "'-', '_' or '*'", detail::printable(s0));
  return s0[0];
}

/// Index of the first stem-like token from `from` on, 0 if none.
std::size_t first_stem(const std::vector<Token>& toks, std::size_t from) {
  for (std::size_t i = from; i < toks.size(); ++i)
    if (looks_like_stem(toks[i].text)) return i;
  return 0;
}

// ---------------------------------------------------------------------------------------------
// SYNONYM.NEW (6.3.2)

/// What the last column of SYNONYM.NEW holds, from its caption line: the old ICAO code (the 3.7
/// layout) or the ICAO designator flag Y/N (the newer layout); Unknown before a caption line.
enum class LastColumn { Unknown, OldCode, IcaoFlag };

/// The last column of a caption line "CC   A/C  MANUFACTURER ... FILE  ICAO /", or `current` for any other comment line.
LastColumn caption_last_column(const std::string& t, LastColumn current) {
  if (t.find("FILE") == std::string::npos || t.find("MANUFACTURER") == std::string::npos) return current;
  if (t.find("ICAO") != std::string::npos) return LastColumn::IcaoFlag;
  if (t.find("OLD") != std::string::npos) return LastColumn::OldCode;
  return current;
}

/// A SYNONYM.NEW data line: 'CD', 1X, A1, 1X, A4, 3X, A18, 1X, A25, 1X, A6, 2X, A4.
SynonymEntry read_new_entry(const std::string& file, const Line& l, LastColumn last_column) {
  const std::string& t = l.text;
  FieldReader r(file, l);
  SynonymEntry e;
  e.line = l.number;
  const std::string sup = r.text(4, 4);
  if (sup.size() != 1 || (sup[0] != '-' && sup[0] != '_' && sup[0] != '*')) r.fail(4, 4, "support type", "'-', '_' or '*' (A1)");
  e.support = sup[0];
  e.code = r.text(6, 9);
  if (e.code.empty() || !looks_like_code(e.code)) r.fail(6, 9, "aircraft code", "an ICAO aircraft designator (A4)");
  e.manufacturer = r.text(13, 30);
  e.model = r.text(32, 56);
  e.file = r.text(58, 63);
  std::string last = r.text(66, 69);
  if (!looks_like_stem(e.file)) {
    // Tolerate a line whose model text pushed the file field out of its columns: take the last stem-like token.
    const auto toks = detail::tokens(body(t, 2));
    int at = -1;
    for (int i = static_cast<int>(toks.size()) - 1; i >= 2; --i)
      if (looks_like_stem(toks[static_cast<std::size_t>(i)].text)) {
        at = i;
        break;
      }
    if (at < 0) r.fail(58, 63, "file", "an OPF/APF file stem such as 'A306__' (A6)");
    e.file = toks[static_cast<std::size_t>(at)].text;
    last = static_cast<std::size_t>(at) + 1 < toks.size() ? toks[static_cast<std::size_t>(at) + 1].text : "";
  }
  const bool flag = last == "Y" || last == "N" || last == "y" || last == "n";
  if (last_column == LastColumn::IcaoFlag || (last_column == LastColumn::Unknown && flag)) {
    if (!last.empty()) {
      if (!flag) r.fail(66, 69, "ICAO", "'Y' or 'N'");
      e.icao = last == "Y" || last == "y";
    }
  } else {
    e.old_code = last;
  }
  return e;
}

// ---------------------------------------------------------------------------------------------
// SYNONYM_ALL.LST (6.3.3)

/// The history column labels of the third caption line "A/C  NAME OR MODEL  MANUFACTURER  FILE  BADA 3.5  V24  V25 ..."
/// into `labels`; any other comment line leaves them as they are.
void read_history_labels(const std::string& t, std::vector<std::string>& labels) {
  const auto p = t.find("FILE");
  if (p == std::string::npos || t.find("MANUFACTURER") == std::string::npos || t.find("ICAO") != std::string::npos ||
      t.find("CODE") != std::string::npos)
    return;
  labels.clear();
  for (const auto& x : wide_fields(body(t, p + 4), 1)) labels.push_back(x.text);
}

/// Model and manufacturer from the columns between the code and the file (tokens 2 to at - 1): split
/// where the listing has a wide gap, else all model.
void model_and_manufacturer(const std::string& t, const std::vector<Token>& toks, std::size_t at, SynonymEntry& e) {
  if (at <= 2) return;
  const int mb = toks[2].b, me = toks[at - 1].e;
  const std::string mid = std::string(detail::columns(t, mb, me));
  const auto w = wide_fields(mid, mb);
  if (w.size() >= 2) {
    e.manufacturer = w.back().text;
    std::string m;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) m += (m.empty() ? "" : " ") + w[i].text;
    e.model = m;
  } else {
    e.model = mid;
  }
}

/// A SYNONYM_ALL.LST aircraft line: support type, code, model, manufacturer, file and the ICAO code of each history column.
SynonymEntry read_all_entry(const std::string& file, const Line& l) {
  const std::string& t = l.text;
  const std::size_t from = t.compare(0, 2, "CD") == 0 ? 2 : 0;
  const std::string b = body(t, from);
  const auto toks = detail::tokens(b, static_cast<int>(from) + 1);
  if (toks.size() < 4) {
    const int cb = toks.empty() ? 1 : toks.front().b, ce = toks.empty() ? 2 : toks.back().e;
    throw LoadError(file, l.number, cb, ce, "aircraft line", "support type, code, model, manufacturer, file and ICAO codes",
                    detail::printable(b));
  }
  SynonymEntry e;
  e.support = support_type(file, l, toks[0]);
  e.line = l.number;
  e.code = upper(toks[1].text);
  const std::size_t at = first_stem(toks, 2);
  if (!at)
    throw LoadError(file, l.number, toks[1].b, toks.back().e, "file", "a file stem such as 'A306__' after the manufacturer",
                    detail::printable(b));
  e.file = toks[at].text;
  model_and_manufacturer(t, toks, at, e);
  for (std::size_t i = at + 1; i < toks.size(); ++i) e.history.push_back(upper(toks[i].text));
  return e;
}
}  // namespace

SynonymFile parse_synonym_new(const std::string& text, const std::string& file) {
  const auto lines = detail::split_nonblank_lines(text, file, "SYNONYM.NEW (BADA 3.7 section 6.3.2)");
  SynonymFile f;
  f.format = SynonymFormat::New;
  f.file = file;
  LastColumn last_column = LastColumn::Unknown;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "FI") == 0) break;
    if (t.compare(0, 2, "CC") == 0) {
      header_dates(t, f);
      last_column = caption_last_column(t, last_column);
      continue;
    }
    if (t.compare(0, 2, "CD") != 0) {
      if (trim(t).empty()) continue;
      throw LoadError(file, l.number, 1, 2, "line type", "'CC', 'CD' or 'FI'", detail::printable(detail::columns(t, 1, 2)));
    }
    f.entries.push_back(read_new_entry(file, l, last_column));
  }
  return f;
}

SynonymFile parse_synonym_lst(const std::string& text, const std::string& file) {
  const auto lines = detail::split_nonblank_lines(text, file, "SYNONYM.LST (BADA 3.7 section 6.3.1)");
  SynonymFile f;
  f.format = SynonymFormat::Lst;
  f.file = file;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "FI") == 0) break;
    if (t.compare(0, 2, "CC") == 0) {
      header_dates(t, f);
      continue;
    }
    if (trim(t).empty()) continue;
    std::size_t from = t.compare(0, 2, "CD") == 0 ? 2 : 0;
    const std::string b = body(t, from);
    const auto toks = detail::tokens(b, static_cast<int>(from) + 1);
    if (toks.empty()) continue;
    const bool continuation = from == 0 && (t[0] == ' ' || t[0] == '\t');
    if (continuation) {
      if (f.entries.empty()) throw LoadError(file, l.number, toks[0].b, toks[0].e, "synonyms", "an aircraft line before a continuation line", toks[0].text);
      for (const auto& x : toks) f.entries.back().synonyms.push_back(upper(x.text));
      continue;
    }
    const char support = support_type(file, l, toks[0]);
    if (toks.size() < 3)
      throw LoadError(file, l.number, toks.back().b, toks.back().e, "file", "aircraft code, name or model, file and synonyms",
                      detail::printable(b));
    SynonymEntry e;
    e.line = l.number;
    e.support = support;
    const std::string ac = toks[1].text;
    // The file field repeats the A/C code (6.3.1 c); else the first later stem-like token.
    std::size_t at = 0;
    for (std::size_t i = 2; i < toks.size() && !at; ++i)
      if (upper(toks[i].text) == upper(ac)) at = i;
    if (!at) at = first_stem(toks, 2);
    if (!at)
      throw LoadError(file, l.number, toks[1].b, toks.back().e, "file", "a file stem such as 'A306__' after the name",
                      detail::printable(b));
    e.file = toks[at].text;
    e.code = strip_underscores(upper(ac));
    e.model = join(toks, 2, at);
    for (std::size_t i = at + 1; i < toks.size(); ++i) e.synonyms.push_back(upper(toks[i].text));
    f.entries.push_back(std::move(e));
  }
  return f;
}

SynonymFile parse_synonym_all(const std::string& text, const std::string& file) {
  const auto lines = detail::split_nonblank_lines(text, file, "SYNONYM_ALL.LST (BADA 3.7 section 6.3.3)");
  SynonymFile f;
  f.format = SynonymFormat::All;
  f.file = file;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "FI") == 0) break;
    if (t.compare(0, 2, "CC") == 0) {
      header_dates(t, f);
      read_history_labels(t, f.history_labels);
      continue;
    }
    if (trim(t).empty()) continue;
    f.entries.push_back(read_all_entry(file, l));
  }
  return f;
}

SynonymFile load_synonyms(const std::filesystem::path& path) {
  const std::string name = upper(path.filename().string());
  const std::string text = read_file(path);
  if (name == "SYNONYM.LST") return parse_synonym_lst(text, path.string());
  if (name.find("ALL") != std::string::npos) return parse_synonym_all(text, path.string());
  return parse_synonym_new(text, path.string());
}

}  // namespace badatp
