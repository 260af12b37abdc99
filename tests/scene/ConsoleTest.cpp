#include "TestWorld.h"

#include "runtime/scene/Console.h"

using namespace kage;

namespace {

struct ConsoleWorld : test::TestWorld {
    scene::EntityManager entities{registries, templates};
    scene::Console console{entities};
    ConsoleWorld() {
        addTemplate("P", R"(<template name="Hero"><component name="Health" type="Health"/>
            <component name="Transform" type="Transform"/><component name="Light" type="Light"/></template>)");
        entities.create("P/Hero", "Player");
        entities.create("P/Hero", "Enemy12");
    }
};

} // namespace

TEST(Console, SetsReadsAndCallsAsInTheThesis) {
    ConsoleWorld w;
    EXPECT_TRUE(w.console.execute("Player.Health.maxHealth 150").ok);
    EXPECT_EQ(w.console.execute("Player.Health.maxHealth").output, "150");
    EXPECT_TRUE(w.console.execute("Player.Transform.position (1, 2, 3)  # comment").ok);
    EXPECT_EQ(w.console.execute("Player.Transform.position").output, "1 2 3");
    EXPECT_TRUE(w.console.execute("Player.Transform.position 4 5 6").ok);
    EXPECT_EQ(w.console.execute("Player.Transform.position").output, "4 5 6");
    scene::ConsoleResult hit = w.console.execute("Enemy12.Health.TakeDamage 30");
    EXPECT_TRUE(hit.ok) << hit.error;
    EXPECT_EQ(hit.output, "70");
    EXPECT_EQ(w.console.execute("Enemy12.Health.health").output, "70");
    EXPECT_TRUE(w.console.execute("Player.Light.type box").ok);
    EXPECT_EQ(w.console.execute("Player.Light.type").output, "box");
    EXPECT_TRUE(w.console.execute("   # only a comment").ok);
}

TEST(Console, ErrorsGiveTheColumnAndADidYouMean) {
    ConsoleWorld w;
    scene::ConsoleResult r = w.console.execute("Playr.Health.maxHealth 1");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.column, 1);
    EXPECT_NE(r.error.find("did you mean `Player`"), std::string::npos);
    r = w.console.execute("Player.Helth.maxHealth 1");
    EXPECT_EQ(r.column, 8);
    EXPECT_NE(r.error.find("did you mean `Health`"), std::string::npos);
    r = w.console.execute("Player.Health.maxHelth 1");
    EXPECT_EQ(r.column, 15);
    EXPECT_NE(r.error.find("did you mean `maxHealth`"), std::string::npos);
    r = w.console.execute("Player.Health.maxHealth lots");
    EXPECT_EQ(r.column, 25);
    EXPECT_NE(r.error.find("not a number"), std::string::npos);
    r = w.console.execute("Player.Health.TakeDamage");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("`amount` (float) is missing"), std::string::npos);
    r = w.console.execute("Player.Health.TakeDamage 1 2");
    EXPECT_EQ(r.column, 28);
    r = w.console.execute("Player.Light.type bxo");
    EXPECT_NE(r.error.find("did you mean `box`"), std::string::npos);
    EXPECT_FALSE(w.console.execute("Player.Health").ok);
    EXPECT_FALSE(w.console.execute("Player.Health.maxHealth \"unterminated").ok);
}

TEST(Console, ScriptsStopAtTheFirstError) {
    ConsoleWorld w;
    scene::ConsoleResult r = w.console.executeScript(
        "Player.Health.maxHealth 10\nPlayer.Health.nope 1\nPlayer.Health.maxHealth 20");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.rfind("line 2:", 0), 0u);
    EXPECT_EQ(w.console.execute("Player.Health.maxHealth").output, "10");
}
