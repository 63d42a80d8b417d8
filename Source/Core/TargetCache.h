// The size-dependent internal targets a context keeps: one set per target layout (viewport size
// and feature set) in use, up to kMaxSets, the least recently used one retired to make room.
// kMaxSets is what the views of one frame may use between them without any call creating
// targets: four-player split screen with a second view each (a mirror, a picture-in-picture, an
// editor's viewports). More layouts than that, used in turn, rebuild a set on every call. A
// retired set may still be read by calls in flight on the GPU, so it is destroyed only
// `retireDelay` calls later (Vulkan: maxCallsInFlight; GL keeps a deleted object alive while
// commands use it, so 0 destroys it at once). `Set` is the backend's native objects.
#pragma once

#include <hbao/Status.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "Core/TargetLayout.h"

namespace hbao::core {

template <typename Set>
class TargetCache {
public:
    static constexpr size_t kMaxSets = 8;

    struct Entry {
        TargetLayout layout;
        uint32_t tileCount = 0;  // tiles in the set's tile buffer; 0: none
        uint64_t lastUsedCall = 0;
        Set set;
    };

    // Reserves the cache's storage, so that keeping and retiring sets never moves them.
    void Init(uint32_t retireDelay) {
        retireDelay_ = retireDelay;
        entries_.reserve(kMaxSets);
        retired_.reserve(kMaxSets + 1);
    }

    // The set for `layout` and `tileCount`, created with create(layout, tileCount, &set) if none
    // is kept. A failed create leaves a set that destroy(set) frees.
    template <typename Create, typename Destroy>
    Result FindOrCreate(const TargetLayout& layout, uint32_t tileCount, uint64_t call,
                        Create&& create, Destroy&& destroy, Entry** out) {
        for (Entry& entry : entries_) {
            if (SameTargets(entry.layout, layout) && entry.tileCount == tileCount) {
                *out = &entry;
                return Result{};
            }
        }
        if (entries_.size() >= kMaxSets) {
            auto oldest = std::min_element(
                entries_.begin(), entries_.end(),
                [](const Entry& a, const Entry& b) { return a.lastUsedCall < b.lastUsedCall; });
            if (last_ == &*oldest) last_ = nullptr;
            if (retireDelay_ == 0) {
                destroy(oldest->set);
            } else {
                retired_.push_back(Retired{std::move(oldest->set), call});
            }
            // Entries after the erased one move down: the last-used pointer follows its entry.
            const size_t erased = static_cast<size_t>(oldest - entries_.begin());
            const size_t lastIndex =
                last_ != nullptr ? static_cast<size_t>(last_ - entries_.data()) : kMaxSets;
            entries_.erase(oldest);
            if (last_ != nullptr) last_ = &entries_[lastIndex > erased ? lastIndex - 1 : lastIndex];
        }
        Entry entry;
        entry.layout = layout;
        entry.tileCount = tileCount;
        const Result made = create(layout, tileCount, &entry.set);
        if (!made) {
            destroy(entry.set);
            return made;
        }
        entries_.push_back(std::move(entry));
        *out = &entries_.back();
        return Result{};
    }

    // Records that `call` uses the entry (the least recently used one retires first).
    void MarkUsed(Entry* entry, uint64_t call) {
        entry->lastUsedCall = call;
        last_ = entry;
    }
    // The entry the newest call used; null before the first call and after it was retired.
    const Entry* LastUsed() const { return last_; }

    // Destroys the retired sets whose delay has passed, as of `calls` calls made.
    template <typename Destroy>
    void CollectRetired(uint64_t calls, Destroy&& destroy) {
        for (size_t i = 0; i < retired_.size();) {
            if (calls - retired_[i].retiredAtCall >= retireDelay_) {
                destroy(retired_[i].set);
                retired_.erase(retired_.begin() + static_cast<std::ptrdiff_t>(i));
            } else {
                ++i;
            }
        }
    }

    // Destroys every set, kept and retired.
    template <typename Destroy>
    void Clear(Destroy&& destroy) {
        for (Entry& entry : entries_)
            destroy(entry.set);
        for (Retired& retired : retired_)
            destroy(retired.set);
        entries_.clear();
        retired_.clear();
        last_ = nullptr;
    }

    // Every set still alive, kept or retired (for the memory a context reports).
    template <typename Visit>
    void ForEachSet(Visit&& visit) const {
        for (const Entry& entry : entries_)
            visit(entry.set);
        for (const Retired& retired : retired_)
            visit(retired.set);
    }

private:
    struct Retired {
        Set set;
        uint64_t retiredAtCall;
    };
    std::vector<Entry> entries_;
    std::vector<Retired> retired_;
    Entry* last_ = nullptr;
    uint32_t retireDelay_ = 0;
};

}  // namespace hbao::core
