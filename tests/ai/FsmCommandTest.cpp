// `kage fsm` end to end: output formats and exit codes.
#include "AiTestSupport.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sys/wait.h>

using namespace kage::ai::test;

namespace {

struct CommandRun {
    int status = -1;
    std::string out;
};

CommandRun runKage(const std::string& arguments) {
    CommandRun run;
    std::string command = std::string(KAGE_EXE) + " " + arguments + " 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
        run.out.append(buffer, n);
    int status = pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

std::string guard() {
    return sourceDir() + "/packages/Base/behaviours/Guard.ssmap";
}

} // namespace

TEST(FsmCommand, CsvAndJsonl) {
    TableFolder folder;
    std::string trace = folder.write("t.csv", "SenseSeePlayer\r\n1\r\n1\r\n");
    CommandRun csv = runKage("fsm " + guard() + " --senses " + trace);
    EXPECT_EQ(csv.status, 0);
    EXPECT_EQ(csv.out, "tick,state\n1,StateAlert\n2,StateHunt\n");
    CommandRun json =
        runKage("fsm " + guard() + " --senses " + trace + " --format jsonl --default StateIdle");
    EXPECT_EQ(json.status, 0);
    EXPECT_EQ(json.out, "{\"tick\":1,\"from\":\"StateIdle\",\"to\":\"StateAlert\",\"table\":"
                        "\"Guard\",\"entry\":\"StateIdle\","
                        "\"sense\":\"SenseSeePlayer\"}\n"
                        "{\"tick\":2,\"from\":\"StateAlert\",\"to\":\"StateHunt\",\"table\":"
                        "\"Guard\",\"entry\":\"StateAlert\","
                        "\"sense\":\"SenseSeePlayer\"}\n");
}

TEST(FsmCommand, ExitCodes) {
    TableFolder folder;
    std::string trace = folder.write("t.csv", "SenseSeePlayer\n1\n");
    std::string badTrace = folder.write("bad.csv", "SenseSeePlayr\n1\n");
    std::string badTable =
        folder.write("bad.ssmap", ssmap("defaults=\"StateIdle\"",
                                        "<state name=\"StateIdle\"><pair sense=\"SenseX\" "
                                        "react=\"StateAlert\"/></state>"));
    std::string noDefaults =
        folder.write("nodefaults.ssmap", ssmap("", "<state name=\"StateIdle\"/>"));
    EXPECT_EQ(runKage("fsm " + guard() + " --senses " + badTrace).status, 1);
    EXPECT_EQ(runKage("fsm " + badTable + " --senses " + trace).status, 1);
    EXPECT_EQ(runKage("fsm " + folder.path() + "/missing.ssmap --senses " + trace).status, 1);
    EXPECT_EQ(runKage("fsm " + guard()).status, 2);
    EXPECT_EQ(runKage("fsm --senses " + trace).status, 2);
    EXPECT_EQ(runKage("fsm " + guard() + " --senses " + trace + " --format xml").status, 2);
    EXPECT_EQ(runKage("fsm " + guard() + " --senses " + trace + " --default StateNope").status, 2);
    EXPECT_EQ(runKage("fsm " + noDefaults + " --senses " + trace).status, 2);
    CommandRun given = runKage("fsm " + noDefaults + " --senses " + trace + " --default StateIdle");
    EXPECT_EQ(given.status, 0);
    EXPECT_EQ(given.out, "tick,state\n1,StateIdle\n");
}
