// SPDX-License-Identifier: Apache-2.0
#include "world/global_poses.h"

#include <utility>

namespace ts::world {

GlobalPoses::GlobalPoses(const Scene& scene) : scene_(scene) {
    const std::vector<EntityId> ids = scene.ids();
    const std::size_t n = ids.size();
    slot_.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        slot_.emplace(toIndex(ids[i]), i);
    poses_.resize(n);
    enter_.assign(n, 0);
    exit_.assign(n, 0);
    // Children by slot; entities whose parent is the world (or, by a bug, missing) are roots.
    std::vector<std::vector<std::size_t>> children(n);
    std::vector<std::size_t> roots;
    for (std::size_t i = 0; i < n; ++i) {
        const Entity& e = *scene.find(ids[i]);
        auto it = e.parent == kWorld ? slot_.end() : slot_.find(toIndex(e.parent));
        (it == slot_.end() ? roots : children[it->second]).push_back(i);
    }
    // Iterative depth-first walk (chains may be thousands deep): a parent's pose is known
    // before its children's. Entities on no path from a root (a cycle, which the scene never
    // builds) keep the identity and visit time 0.
    std::size_t clock = 1;
    std::vector<std::pair<std::size_t, std::size_t>> stack; // slot, next child
    for (std::size_t root : roots) {
        poses_[root] = scene.find(ids[root])->local;
        enter_[root] = clock++;
        stack.emplace_back(root, 0);
        while (!stack.empty()) {
            auto& [k, next] = stack.back();
            if (next == children[k].size()) {
                exit_[k] = clock++;
                stack.pop_back();
                continue;
            }
            const std::size_t c = children[k][next++];
            const Entity& parent = *scene.find(ids[k]);
            const Entity& child = *scene.find(ids[c]);
            geometry::Pose frame = poses_[k];
            if (!child.parentSurface.empty())
                if (const SupportSurface* s = parent.surface(child.parentSurface))
                    frame = frame * s->entity_T_surface;
            poses_[c] = frame * child.local;
            enter_[c] = clock++;
            stack.emplace_back(c, 0); // invalidates k and next: not used after this
        }
    }
}

const geometry::Pose& GlobalPoses::operator()(EntityId id) const {
    static const geometry::Pose identity;
    auto it = slot_.find(toIndex(id));
    return it == slot_.end() ? identity : poses_[it->second];
}

std::optional<geometry::Pose> GlobalPoses::surface(EntityId owner, std::string_view name) const {
    const Entity* e = scene_.find(owner);
    if (!e) return std::nullopt;
    const SupportSurface* s = e->surface(name);
    if (!s) return std::nullopt;
    return (*this)(owner)*s->entity_T_surface;
}

geometry::Aabb GlobalPoses::worldAabb(EntityId id) const {
    geometry::Aabb box;
    const Entity* e = scene_.find(id);
    if (!e) return box;
    const geometry::Pose& world_T_e = (*this)(id);
    for (const auto& s : e->shapes)
        box.extend(geometry::shapeAabb(s.shape, world_T_e * s.entity_T_shape));
    return box;
}

bool GlobalPoses::isAncestor(EntityId ancestor, EntityId id) const {
    if (ancestor == id) return true;
    auto b = slot_.find(toIndex(id));
    if (b == slot_.end()) return false;
    if (ancestor == kWorld) return true;
    auto a = slot_.find(toIndex(ancestor));
    if (a == slot_.end()) return false;
    const std::size_t ia = a->second, ib = b->second;
    if (enter_[ia] == 0 || enter_[ib] == 0) return scene_.isAncestor(ancestor, id);
    return enter_[ia] < enter_[ib] && exit_[ib] < exit_[ia];
}

} // namespace ts::world
