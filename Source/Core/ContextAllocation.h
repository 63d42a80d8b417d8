// Every backend's context object is made and freed the same way: with the application's custom
// heap when it gave one (else operator new), constructed in place, initialised, and on failure
// released again; Release destroys it and frees it with the heap it came from.
#pragma once

#include <hbao/Heap.h>
#include <hbao/Status.h>

#include <new>

#include "Core/ResultBuilder.h"
#include "Core/Validation.h"
#include "Core/VersionCheck.h"

namespace hbao::core {

// Impl: the backend's context class, with Result Init(const CreateInfo&) and Release().
template <typename Impl, typename Interface, typename CreateInfo>
Result CreateContextObject(const CreateInfo& createInfo, Interface** context) {
    if (context == nullptr) return Fail(Status::NullArgument, "context is null");
    *context = nullptr;
    Result r = CheckHeaderVersion(createInfo.headerVersion);
    if (!r) return r;
    r = ValidateCustomHeap(createInfo.heap);
    if (!r) return r;
    void* memory = createInfo.heap.allocate != nullptr
                       ? createInfo.heap.allocate(sizeof(Impl), alignof(Impl), createInfo.heap.user)
                       : ::operator new(sizeof(Impl), std::nothrow);
    if (memory == nullptr) return Fail(Status::MemoryAllocationFailed, "the context object");
    auto* impl = new (memory) Impl();
    r = impl->Init(createInfo);
    if (!r) {
        impl->Release();
        return r;
    }
    *context = impl;
    return Success();
}

// The end of Impl::Release, after the backend has freed its GPU objects.
template <typename Impl>
void DestroyContextObject(Impl* impl, const CustomHeap heap) {
    impl->~Impl();
    if (heap.deallocate != nullptr) {
        heap.deallocate(impl, heap.user);
    } else {
        ::operator delete(impl);
    }
}

}  // namespace hbao::core
