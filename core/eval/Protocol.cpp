#include "core/eval/Protocol.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mensura::eval {

std::string Protocol::name() const {
  switch (kind) {
  case Kind::Close: return "close";
  case Kind::Real: return "real";
  case Kind::Meas: return "meas";
  case Kind::Shell: break;
  }
  std::ostringstream out;
  out << k; // 2 -> "2", 2.5 -> "2.5"
  return out.str();
}

const char* toString(Method method) {
  switch (method) {
  case Method::FeatureAnalysis: return "fa";
  case Method::Sgplvm: return "sgplvm";
  case Method::Pca: return "pca";
  case Method::Full: return "full";
  }
  return "?";
}

namespace {

std::vector<std::string> items(const std::string& list, const char* what) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(list);
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) throw std::invalid_argument(std::string("empty item in the ") + what + " list");
    if (std::find(out.begin(), out.end(), item) != out.end())
      throw std::invalid_argument(std::string(what) + " '" + item + "' is listed twice");
    out.push_back(item);
  }
  if (out.empty()) throw std::invalid_argument(std::string("no ") + what + " given");
  return out;
}

} // namespace

std::vector<Protocol> parseProtocols(const std::string& list) {
  std::vector<Protocol> out;
  for (const std::string& item : items(list, "protocol")) {
    if (item == "close") out.push_back({Protocol::Kind::Close, 0.0});
    else if (item == "real") out.push_back({Protocol::Kind::Real, 0.0});
    else if (item == "meas") out.push_back({Protocol::Kind::Meas, 0.0});
    else {
      double k = 0.0;
      const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), k);
      if (error != std::errc() || end != item.data() + item.size() || !std::isfinite(k) ||
          !(k > 0.0) || k > 100.0)
        throw std::invalid_argument("protocol '" + item +
                                    "' is not close, real, meas or a Mahalanobis radius in "
                                    "(0, 100]");
      out.push_back({Protocol::Kind::Shell, k});
    }
  }
  return out;
}

std::vector<Method> parseMethods(const std::string& list) {
  std::vector<Method> out;
  for (const std::string& item : items(list, "method")) {
    if (item == "fa") out.push_back(Method::FeatureAnalysis);
    else if (item == "sgplvm") out.push_back(Method::Sgplvm);
    else if (item == "pca") out.push_back(Method::Pca);
    else if (item == "full") out.push_back(Method::Full);
    else throw std::invalid_argument("method '" + item + "' is not fa, sgplvm, pca or full");
  }
  return out;
}

} // namespace mensura::eval
