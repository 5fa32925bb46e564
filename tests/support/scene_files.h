// The bundled scenes of one data/ folder, by name (file stem), sorted: tests that must
// cover "every scene in data/paper and data/hard" read the folder, so a scene added
// there is covered without editing a list.
#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

inline std::vector<std::string> scene_names(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".json") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}
