package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.modules.it.ForeignClients;
import macs.ofai.learning.modules.it.TestDatabase;
import macs.ofai.learning.modules.it.Workspace;

/**
 * Every SQL statement the module README shows for sqlite3 and psql runs, unchanged, in that client
 * on a database holding the demo's affordances, and the questions with an answer answer.
 */
class ReadmeQueriesTest {

    @TempDir
    Path dir;

    /** The statements of the README's sql block under "The same questions three ways". */
    static List<String> statements() throws Exception {
        String readme = Files.readString(Workspace.root().resolve("learning-modules/README.md"));
        int section = readme.indexOf("### The same questions three ways");
        int start = readme.indexOf("```sql\n", section) + "```sql\n".length();
        String block = readme.substring(start, readme.indexOf("```", start));
        List<String> out = new ArrayList<>();
        StringBuilder b = new StringBuilder();
        for (String line : block.split("\n")) {
            if (line.startsWith("--")) {
                continue;
            }
            b.append(line).append('\n');
            if (line.endsWith(";")) {
                out.add(b.toString().strip());
                b.setLength(0);
            }
        }
        return out;
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void theReadmesQueriesRunInTheDatabasesOwnClients(TestDatabase kind) throws Exception {
        List<String> sql = statements();
        assertEquals(7, sql.size(), "the README's statements: " + sql);
        DatabaseLocation l = kind.location(dir, "readme");
        try (AffordanceDatabase db = AffordanceDatabase.open(l, new FeedbackPolicy(0.5, 1))) {
            db.put(AffordanceDatabaseTest.demo());
            db.report(new UsageReport(DemoData.SPACE, DemoData.SPACE + "/GraphPartitioner/1/CUE",
                    DemoData.SPACE + "/GraphPartitioner/1/OUTCOME", null, "readme", 0));
        }
        List<List<String>> answers = new ArrayList<>();
        for (String q : sql) {
            answers.add(ForeignClients.query(l, q));
        }
        assertEquals(List.of(DemoData.SPACE), answers.get(0), "behaviours");
        assertEquals(2, answers.get(1).size(), "list: " + answers.get(1));
        assertTrue(answers.get(2).get(0).startsWith(DemoData.SPACE + "\t" + DemoData.SPACE + "/GraphPartitioner/1/OUTCOME\t1\t2"),
                "predict: " + answers.get(2));
        assertEquals(1, answers.get(3).size(), "history: " + answers.get(3));
        assertEquals(1, answers.get(4).size(), "doubtful: " + answers.get(4));
        for (List<String> a : answers) {
            assertFalse(a.isEmpty(), "a question without an answer: " + answers);
        }
    }
}
