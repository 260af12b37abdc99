#pragma once

#include <functional>
#include <memory>
#include <typeindex>
#include <unordered_map>
#include <vector>

namespace kage::scene {

/**
 * Typed events. Every entity has a bus of its own (entity-scoped events such as "damaged"),
 * and the entity manager has the global one (such as "player spotted").
 * \code
 * struct Damaged { float amount; };
 * auto subscription = entity.events().subscribe<Damaged>([](const Damaged& e) { ... });
 * entity.events().emit(Damaged{10});
 * \endcode
 * A subscription ends when its handle is destroyed. Handlers may subscribe or unsubscribe
 * while an event is being delivered; those changes take effect for the next emit.
 */
class EventBus {
public:
    class Subscription {
    public:
        Subscription() = default;
        bool active() const { return m_token && *m_token; }
        void reset() {
            if (m_token) *m_token = false;
            m_token.reset();
        }
        ~Subscription() { reset(); }
        Subscription(Subscription&&) = default;
        Subscription& operator=(Subscription&& other) {
            reset();
            m_token = std::move(other.m_token);
            return *this;
        }

    private:
        friend class EventBus;
        explicit Subscription(std::shared_ptr<bool> token) : m_token(std::move(token)) {}
        std::shared_ptr<bool> m_token;
    };

    template <class E> [[nodiscard]] Subscription subscribe(std::function<void(const E&)> handler) {
        auto token = std::make_shared<bool>(true);
        m_handlers[std::type_index(typeid(E))].push_back(
            {token, [h = std::move(handler)](const void* e) { h(*static_cast<const E*>(e)); }});
        return Subscription(token);
    }

    template <class E> void emit(const E& event) {
        auto it = m_handlers.find(std::type_index(typeid(E)));
        if (it == m_handlers.end()) return;
        auto snapshot = it->second; // handlers may change the list
        for (const Handler& h : snapshot)
            if (*h.alive) h.call(&event);
        auto& list = m_handlers[std::type_index(typeid(E))];
        std::erase_if(list, [](const Handler& h) { return !*h.alive; });
    }

    template <class E> std::size_t subscriberCount() const {
        auto it = m_handlers.find(std::type_index(typeid(E)));
        if (it == m_handlers.end()) return 0;
        std::size_t n = 0;
        for (const Handler& h : it->second)
            n += *h.alive ? 1 : 0;
        return n;
    }

private:
    struct Handler {
        std::shared_ptr<bool> alive;
        std::function<void(const void*)> call;
    };
    std::unordered_map<std::type_index, std::vector<Handler>> m_handlers;
};

} // namespace kage::scene
