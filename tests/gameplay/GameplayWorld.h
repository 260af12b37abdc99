#pragma once

// A world for the gameplay rules without the engine: the built-in registries, a few templates,
// entities made from a scene written inline, and the WorldContext a system's step() sees. The
// player is the entity with a PlayerController component (registered here when the built-in
// modules do not register it).

#include "runtime/engine/Engine.h"
#include "runtime/gameplay/Session.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/io/Project.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Registry.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/System.h"
#include "runtime/scene/Template.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace kage::test {

struct GameplayWorld {
    scene::Registries registries;
    scene::TemplateLibrary templates{registries};
    std::unique_ptr<scene::EntityManager> entities;
    io::PackageFileSystem files;
    io::Project project;
    scene::SceneDescription scene;
    gameplay::Session session;
    long long tick = 0;

    GameplayWorld() {
        engine::registerBuiltinModules(registries);
        if (!registries.componentTypes.find("PlayerController"))
            registries.component("PlayerController", "The player (tests).").done();
        addTemplate(R"(<template name="Hero">
            <component name="Transform" type="Transform"/>
            <component name="Health" type="Health"/>
            <component name="PlayerController" type="PlayerController"/>
        </template>)");
        addTemplate(R"(<template name="Sentry">
            <component name="Transform" type="Transform"/>
            <component name="Health" type="Health"/>
            <component name="Agent" type="Agent"/>
        </template>)");
        addTemplate(R"(<template name="Crate">
            <component name="Transform" type="Transform"/>
            <component name="Tags" type="Tags"/>
        </template>)");
        addTemplate(R"(<template name="Box">
            <component name="Transform" type="Transform"/>
            <component name="Trigger" type="TriggerVolume"/>
        </template>)");
        addTemplate(R"(<template name="Item">
            <component name="Transform" type="Transform"/>
            <component name="Pickup" type="Pickup"/>
        </template>)");
        addTemplate(R"(<template name="Keeper">
            <component name="Score" type="Score"/>
        </template>)");
    }

    void addTemplate(const std::string& xml) {
        core::Diagnostics d;
        auto document = io::parseXml(xml, "T.ktemplate", d);
        ASSERT_TRUE(document) << d.toString();
        auto t = scene::templateFromXml(*document, "T", d);
        ASSERT_TRUE(t) << d.toString();
        templates.put(std::move(*t));
    }

    /** Makes the entities of a scene whose <entities> section is `body`, from file Test.kscene
     *  (line 1 is the <scene> element, `body` starts on line 2). */
    void load(const std::string& body, const std::string& primary = "") {
        std::string xml = "<scene name=\"Test\">\n";
        if (!primary.empty()) xml += "<primary>" + primary + "</primary>";
        xml += "<entities>" + body + "</entities></scene>";
        core::Diagnostics d;
        auto document = io::parseXml(xml, "Test.kscene", d);
        ASSERT_TRUE(document) << d.toString();
        auto description = scene::sceneFromXml(*document, d);
        ASSERT_TRUE(description) << d.toString();
        scene = std::move(*description);
        scene.path = "Test.kscene";
        entities = std::make_unique<scene::EntityManager>(registries, templates);
        entities->instantiate(scene, d);
        ASSERT_FALSE(d.hasErrors()) << d.toString();
    }

    scene::WorldContext context() {
        return {*entities, files, project, scene, 1.0 / 60.0, tick, 0};
    }
    scene::Entity& entity(const std::string& name) {
        scene::Entity* e = entities->find(name);
        EXPECT_NE(e, nullptr) << name;
        return *e;
    }
    void moveTo(const std::string& name, const glm::vec3& position) {
        entity(name).component("Transform")->set("position", position);
    }
};

/** An entity element: `<entity name=N template=T/TEMPLATE>` with component property overrides
 *  given as `Component.property=value` pairs, each on a line of its own. */
inline std::string entityXml(const std::string& name, const std::string& templateName,
                             const std::vector<std::pair<std::string, std::string>>& values = {}) {
    std::string xml = "<entity name=\"" + name + "\" template=\"T/" + templateName + "\">\n";
    for (const auto& [key, value] : values) {
        auto dot = key.find('.');
        xml += "<component name=\"" + key.substr(0, dot) + "\"><property name=\"" +
               key.substr(dot + 1) + "\" value=\"" + value + "\"/></component>\n";
    }
    return xml + "</entity>\n";
}

} // namespace kage::test
