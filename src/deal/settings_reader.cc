#include "deal/settings_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wearlab::deal {

namespace {

std::string format_value(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

}  // namespace

SettingsReader::SettingsReader(std::string learner, const SettingsList& list)
    : learner_(std::move(learner)), list_(list) {
  for (std::size_t i = 0; i < list_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (list_[i].first == list_[j].first) {
        throw std::invalid_argument(learner_ + " setting " + list_[i].first +
                                    " given twice, expected each key once");
      }
    }
  }
}

const double* SettingsReader::find(const std::string& key) {
  valid_.push_back(key);
  for (const auto& [k, v] : list_) {
    if (k == key) {
      return &v;
    }
  }
  return nullptr;
}

void SettingsReader::read(const std::string& key, double& value) {
  if (const double* v = find(key)) {
    require_setting(std::isfinite(*v), learner_, key, *v, "a finite number");
    value = *v;
  }
}

void SettingsReader::read(const std::string& key, int& value) {
  if (const double* v = find(key)) {
    require_setting(std::isfinite(*v) && std::floor(*v) == *v && std::abs(*v) < 1e9, learner_, key,
                    *v, "an integer");
    value = static_cast<int>(*v);
  }
}

void SettingsReader::read(const std::string& key, bool& value) {
  if (const double* v = find(key)) {
    require_setting(*v == 0.0 || *v == 1.0, learner_, key, *v, "0 or 1");
    value = *v == 1.0;
  }
}

void SettingsReader::finish() const {
  std::string unknown;
  for (const auto& [k, v] : list_) {
    if (std::find(valid_.begin(), valid_.end(), k) == valid_.end()) {
      unknown += (unknown.empty() ? "" : ", ") + k;
    }
  }
  if (!unknown.empty()) {
    std::string valid;
    for (const auto& k : valid_) {
      valid += (valid.empty() ? "" : ", ") + k;
    }
    throw std::invalid_argument(learner_ + ": unknown setting " + unknown +
                                "; valid settings: " + (valid.empty() ? "(none)" : valid));
  }
}

void require_setting(bool ok, const std::string& learner, const std::string& key, double value,
                     const std::string& expected) {
  if (!ok) {
    throw std::invalid_argument(learner + " setting " + key + " = " + format_value(value) +
                                ": expected " + expected);
  }
}

}  // namespace wearlab::deal
