#include "core/scene.h"

#include <algorithm>
#include <cctype>

namespace attache {
namespace {

// Scene names are PDDL object names, and PDDL is case-insensitive: the loader rejects names that
// differ only in case, so a case-insensitive lookup is unambiguous and accepts names that went
// through a lower-casing PDDL front end.
bool same_name(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

template <typename T>
T* find_by_name(std::vector<T>& items, const std::string& name) {
  for (T& item : items)
    if (item.name == name) return &item;
  for (T& item : items)
    if (same_name(item.name, name)) return &item;
  return nullptr;
}

template <typename T>
const T* find_by_name(const std::vector<T>& items, const std::string& name) {
  return find_by_name(const_cast<std::vector<T>&>(items), name);
}

}  // namespace

const Grasp* MovableObject::find_grasp(const std::string& grasp_name) const {
  return find_by_name(grasps, grasp_name);
}

const SceneObject* Scene::find_static(const std::string& object_name) const {
  return find_by_name(statics, object_name);
}

const MovableObject* Scene::find_movable(const std::string& object_name) const {
  return find_by_name(movables, object_name);
}

MovableObject* Scene::find_movable(const std::string& object_name) {
  return find_by_name(movables, object_name);
}

const Place* Scene::find_place(const std::string& place_name) const {
  return find_by_name(places, place_name);
}

std::size_t Scene::static_triangles() const {
  std::size_t n = 0;
  for (const SceneObject& o : statics) n += o.mesh_O.num_triangles();
  return n;
}

std::size_t Scene::movable_triangles() const {
  std::size_t n = 0;
  for (const MovableObject& o : movables) n += o.mesh_O.num_triangles();
  return n;
}

}  // namespace attache
