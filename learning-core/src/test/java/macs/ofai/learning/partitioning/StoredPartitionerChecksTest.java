package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.StorageException;

/**
 * Stored GraphPartitioners whose thresholds, counts or DSG structure no partitioning can produce
 * are refused with file and line (issue 10: threshold -5 or 1e400, {@code sets="-4"} and a DSG of
 * two nodes of one channel were read without complaint).
 */
class StoredPartitionerChecksTest {

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "negative threshold|threshold=\"0.12\">0 1 2 2|threshold=\"-5\">0 1 2 2|outside [0, 1]",
        "overflowing threshold|threshold=\"0.12\">0 1 2 2|threshold=\"1e400\">0 1 2 2|too large for a double",
        "hex threshold|threshold=\"0.12\">0 1 2 2|threshold=\"0x1p-3\">0 1 2 2|not a number",
        "negative provenance count|sets=\"4\"|sets=\"-4\"|negative",
        "provenance counting fewer sets than clustered|sets=\"4\"|sets=\"3\"|3 TrajectorySets",
        "label below -1|threshold=\"0.12\">0 1 2 2|threshold=\"0.15\">0 1 -2 2|neither a cluster",
        "non-ASCII label|threshold=\"0.12\">0 1 2 2|threshold=\"0.15\">0 ١ 2 2|not an integer",
        "negative cluster in a DSG|comparator=\"macs.ofai.learning.data.types.Index\">1</Node>|comparator=\"macs.ofai.learning.data.types.Index\">-1</Node>|negative",
    })
    void refusedWithFileAndLine(String what, String from, String to, String message, @TempDir Path dir) throws Exception {
        Path loc = GraphPartitionerStorageTest.write(GraphPartitionerStorageTest.partitioned(), dir);
        Path f = GraphPartitionerStorageTest.partitionerFile(loc);
        String good = Files.readString(f);
        assertTrue(good.contains(from), "the stored form holds " + from + ":\n" + good);
        Files.writeString(f, good.replaceFirst(java.util.regex.Pattern.quote(from), java.util.regex.Matcher.quoteReplacement(to)));
        StorageException e = assertThrows(StorageException.class, () -> GraphPartitionerStorageTest.read(loc), what);
        assertTrue(e.getMessage().contains(message), e.getMessage());
        assertEquals(f.toString(), e.getFile(), e.getMessage());
        assertTrue(e.getLine() > 0, e.getMessage());
    }

    @org.junit.jupiter.api.Test
    void aDsgOfTwoNodesOfOneChannelIsRefused(@TempDir Path dir) throws Exception {
        Path loc = GraphPartitionerStorageTest.write(GraphPartitionerStorageTest.partitioned(), dir);
        Path f = GraphPartitionerStorageTest.partitionerFile(loc);
        String good = Files.readString(f);
        // DSG 1 becomes Channel B under its two comparators, both describing {ts03}: one channel only
        String dsg1 = good.substring(good.indexOf("<DSG number=\"1\">"), good.indexOf("</DSG>", good.indexOf("<DSG number=\"1\">")));
        String bad = good.replace(dsg1, "<DSG number=\"1\">\n"
                + "      <Node trajectory=\"Channel B\" comparator=\"java.lang.Double-Area\">1</Node>\n"
                + "      <Node trajectory=\"Channel B\" comparator=\"java.lang.Double-Correlation\">1</Node>\n    ")
                .replace("<MinimumSupport>2</MinimumSupport>", "<MinimumSupport>1</MinimumSupport>");
        Files.writeString(f, bad);
        StorageException e = assertThrows(StorageException.class, () -> GraphPartitionerStorageTest.read(loc));
        assertTrue(e.getMessage().contains("DSG 1") && e.getMessage().contains("trajectory ID only"), e.getMessage());
        assertEquals(f.toString(), e.getFile());
        int line = (int) bad.substring(0, bad.indexOf("</DSG>", bad.indexOf("<DSG number=\"1\">"))).lines().count();
        assertEquals(line, e.getLine(), "the line of DSG 1's end: " + e.getMessage());
    }
}
