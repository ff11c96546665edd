package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * The layering of DESIGN 1, enforced (issue 26 item 5): dependencies point one way, core ← modules
 * ← esgm-bridge ← kurt2-esgm, and kurt2-jni stands on core alone; nothing outside learning-core
 * reaches into its {@code io.internal} or {@code data.internal}. Read from every main source's code
 * (imports and qualified names, comments left out), so that a new reference across a boundary fails
 * here before it can become a cycle; learning-core's module descriptor enforces its own exports for
 * code on the module path.
 */
class LayeringTest {
    private static final Pattern REFERENCE = Pattern.compile("\\bmacs\\.ofai\\.[a-z][\\w.]*");

    /** Per Maven module: project packages its main code must not name. */
    private static final Map<String, List<String>> FORBIDDEN = Map.of(
            "learning-core", List.of("macs.ofai.learning.modules", "macs.ofai.learning.esgm", "macs.ofai.esgm",
                    "macs.ofai.robot", "macs.ofai.tools"),
            "learning-modules", List.of("macs.ofai.learning.esgm", "macs.ofai.esgm", "macs.ofai.robot",
                    "macs.ofai.learning.io.internal", "macs.ofai.learning.data.internal"),
            "esgm-bridge", List.of("macs.ofai.robot", "macs.ofai.learning.io.internal", "macs.ofai.learning.data.internal"),
            "kurt2-jni", List.of("macs.ofai.learning.modules", "macs.ofai.learning.esgm", "macs.ofai.esgm", "macs.ofai.tools",
                    "macs.ofai.learning.io.internal", "macs.ofai.learning.data.internal"),
            "kurt2-esgm", List.of("macs.ofai.learning.io.internal", "macs.ofai.learning.data.internal"),
            "bench", List.of("macs.ofai.learning.io.internal.SetJournal"));

    @Test
    void dependenciesPointOneWay() throws IOException {
        List<String> crossings = new ArrayList<>();
        for (Map.Entry<String, List<String>> m : FORBIDDEN.entrySet()) {
            Path main = Repository.root().resolve(m.getKey()).resolve("src/main/java");
            try (Stream<Path> files = Files.walk(main)) {
                for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                    List<String> lines = Files.readAllLines(f);
                    boolean comment = false;
                    for (int i = 0; i < lines.size(); i++) {
                        String line = lines.get(i).strip();
                        if (line.startsWith("/*")) {
                            comment = true;
                        }
                        boolean skip = comment || line.startsWith("//") || line.startsWith("*");
                        if (line.contains("*/")) {
                            comment = false;
                        }
                        if (skip) {
                            continue;
                        }
                        Matcher r = REFERENCE.matcher(line);
                        while (r.find()) {
                            for (String no : m.getValue()) {
                                if (r.group().equals(no) || r.group().startsWith(no + ".")) {
                                    crossings.add(m.getKey() + ": " + main.relativize(f) + ":" + (i + 1) + " names " + r.group());
                                }
                            }
                        }
                    }
                }
            }
        }
        assertEquals(List.of(), crossings, "references across the layers of DESIGN 1");
    }
}
