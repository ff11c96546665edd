package macs.ofai.tools;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The parameter tables of learning-modules/README.md are those the modules' declarations give,
 * and every module of a shipped config has one.
 */
class ParameterTablesTest {

    static final Path ROOT = Path.of(System.getProperty("macs.root", ".."));
    static final Path README = ROOT.resolve("learning-modules/README.md");

    @Test
    void theReadmeTablesAreTheDeclarations() throws IOException {
        List<ParameterTables.Mismatch> m = ParameterTables.check(README);
        assertTrue(m.isEmpty(), () -> m + "\nrefresh with: bin/ModuleManager --class macs.ofai.tools.ParameterTables"
                + " --write learning-modules/README.md");
    }

    @Test
    void everyModuleOfTheShippedConfigsHasATable() throws IOException {
        TreeSet<String> types = new TreeSet<>();
        Pattern type = Pattern.compile("<Type>\\s*([\\w.]+)\\s*</Type>");
        try (var files = Files.list(ROOT.resolve("config"))) {
            for (Path f : files.filter(p -> p.toString().endsWith(".xml")).toList()) {
                Matcher x = type.matcher(Files.readString(f));
                if (x.find() && x.group(1).startsWith("macs.ofai.learning.modules.")) {
                    types.add(x.group(1));
                }
            }
        }
        List<String> documented = ParameterTables.modules(README);
        List<String> missing = new ArrayList<>(types);
        missing.removeAll(documented);
        assertEquals(List.of(), missing, "modules of config/ without a parameter table in " + README);
        assertTrue(documented.contains("common"));
    }

    @Test
    void aTableThatDisagreesWithTheDeclarationsIsFound(@TempDir Path dir) throws IOException {
        Path copy = dir.resolve("README.md");
        String text = Files.readString(README);
        String changed = text.replace("| `Threshold` | integer in 1.. | required |", "| `Threshold` | integer in 1.. | 4 |");
        assertTrue(!changed.equals(text), "the README documents PartitioningControlModuleCounterBased's Threshold");
        Files.writeString(copy, changed);
        List<ParameterTables.Mismatch> m = ParameterTables.check(copy);
        assertEquals(1, m.size(), m.toString());
        assertEquals("macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased", m.get(0).module());
        assertEquals(1, ParameterTables.write(copy));
        assertEquals(text, Files.readString(copy), "--write restores the table from the declarations");
        assertEquals(List.of(), ParameterTables.check(copy));
    }
}
