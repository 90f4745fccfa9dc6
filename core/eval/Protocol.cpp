#include "core/eval/Protocol.h"

#include "core/fit/PredictionParameterTable.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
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

namespace {

// The prediction method behind each of ours; sgplvm is the evaluation's own.
std::optional<mensura::Method> predictionMethodOf(Method method) {
  switch (method) {
  case Method::FeatureAnalysis: return mensura::Method::FeatureAnalysis;
  case Method::Pca: return mensura::Method::Pca;
  case Method::Full: return mensura::Method::Full;
  case Method::Sgplvm: break;
  }
  return std::nullopt;
}

constexpr const char* sgplvmName = "sgplvm";

} // namespace

const char* toString(Method method) {
  if (const auto m = predictionMethodOf(method)) return mensura::toString(*m);
  return sgplvmName;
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
    if (item == sgplvmName) {
      out.push_back(Method::Sgplvm);
      continue;
    }
    const std::optional<mensura::Method> m = methodFromString(item);
    if (!m)
      throw std::invalid_argument("method '" + item + "' is not " + sgplvmName + ", " +
                                  methodList());
    for (const Method ours : {Method::FeatureAnalysis, Method::Pca, Method::Full})
      if (predictionMethodOf(ours) == m) out.push_back(ours);
  }
  return out;
}

} // namespace mensura::eval
