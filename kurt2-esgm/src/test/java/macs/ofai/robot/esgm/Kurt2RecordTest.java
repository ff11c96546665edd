package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** Kurt2Record on a short session: what it writes, that it repeats, and what it refuses. */
class Kurt2RecordTest {
    static final Path WORLD = Path.of(System.getProperty("macs.root", "..")).resolve("kurt2-jni/worlds/traversability.world");

    @Test
    @Timeout(300)
    void aRecordingIsWholeAndRepeats(@TempDir Path dir) throws Exception {
        Kurt2Record.Summary a = Kurt2Record.record(new Kurt2Record.Settings(WORLD, dir.resolve("a"), 3, 12, null));
        Kurt2Record.Summary b = Kurt2Record.record(new Kurt2Record.Settings(WORLD, dir.resolve("b"), 3, 12, null));
        assertEquals(12, a.drives());
        List<String> log = Files.readAllLines(dir.resolve("a/applications.tsv"));
        assertEquals(log, Files.readAllLines(dir.resolve("b/applications.tsv")), "the same world, seed and start");
        assertEquals(a.applications(), log.size());
        assertEquals(12, log.stream().filter(l -> l.startsWith("drive-forward\t")).count());
        for (String l : log) {
            assertEquals(9, l.split("\t").length, l);
        }
        try (var s = Files.list(dir.resolve("a/kurt2/drive-forward"))) {
            assertTrue(s.filter(p -> p.getFileName().toString().startsWith("ts")).count() >= 12);
        }
        assertTrue(Files.readString(dir.resolve("a/recording.txt")).contains("seed 3"));
        try (var s = Files.list(dir)) {
            assertEquals(List.of("a", "b"), s.map(p -> p.getFileName().toString()).sorted().toList(), "no staging left");
        }
    }

    @Test
    void refusesAStartInsideSomethingAndAFolderThatHoldsData(@TempDir Path dir) throws Exception {
        // drum-s stands at (4.0, 1.7)
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Kurt2Record.record(
                new Kurt2Record.Settings(WORLD, dir.resolve("x"), 1, 5, new double[] {4.0, 1.7, 0})));
        assertTrue(e.getMessage().contains("drum-s"), e.getMessage());
        Files.createDirectories(dir.resolve("full"));
        Files.writeString(dir.resolve("full/mine.txt"), "the user's");
        assertThrows(java.io.IOException.class, () -> Kurt2Record.record(new Kurt2Record.Settings(WORLD,
                dir.resolve("full"), 1, 5, null)));
        assertEquals("the user's", Files.readString(dir.resolve("full/mine.txt")));
        assertTrue(!Files.exists(dir.resolve("x")));
    }
}
