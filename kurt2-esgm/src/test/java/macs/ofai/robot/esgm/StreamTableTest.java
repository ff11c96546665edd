package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;

/**
 * The table of the robot's streams in kurt2-esgm/README.md is the declaration's
 * ({@link RobotStreams#table()}, issue 26 item 4): it fails when the README and the declaration
 * disagree, and writes the declared table to target/stream-table.md to paste.
 */
class StreamTableTest {
    static final String BEGIN = "<!-- streams: RobotStreams.table() -->\n";
    static final String END = "<!-- end streams -->";

    @Test
    void theReadmesTableIsTheDeclarations() throws IOException {
        Path readme = Path.of(System.getProperty("macs.root", "..")).resolve("kurt2-esgm/README.md");
        String text = Files.readString(readme, StandardCharsets.UTF_8);
        int a = text.indexOf(BEGIN);
        int b = text.indexOf(END);
        assertTrue(a >= 0 && b > a, "kurt2-esgm/README.md has no stream-table markers");
        String declared = RobotStreams.table();
        Files.writeString(Path.of("target/stream-table.md"), declared, StandardCharsets.UTF_8);
        assertEquals(declared, text.substring(a + BEGIN.length(), b),
                "kurt2-esgm/README.md's stream table differs from RobotStreams' declaration (target/stream-table.md)");
    }

    @Test
    void everyStreamIsDeclaredOnceAndSampledInItsOrder() {
        var names = RobotStreams.all(true).stream().map(RobotStreams.Stream::name).toList();
        assertEquals(names.size(), new java.util.TreeSet<>(names).size(), "a stream declared twice: " + names);
        assertEquals(RobotStreams.all(false), RobotStreams.all(true).subList(0, RobotStreams.all(false).size()),
                "the camera's stream comes last");
        assertTrue(RobotStreams.table().contains("`camera blob`"), RobotStreams.table());
    }
}
