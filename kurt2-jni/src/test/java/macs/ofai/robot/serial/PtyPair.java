package macs.ofai.robot.serial;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

import macs.ofai.robot.testing.RequiredTools;

/**
 * A pty pair made by socat ({@code socat pty,raw,echo=0,link=A pty,raw,echo=0,link=B}): bytes
 * written on one end arrive on the other. Without socat the test is skipped, or fails under CI=true.
 */
@SuppressWarnings("try")
final class PtyPair implements AutoCloseable {
    final Path a;
    final Path b;
    private final Process socat;
    private final Path dir;

    private PtyPair(Path dir, Process socat) {
        this.dir = dir;
        this.a = dir.resolve("a");
        this.b = dir.resolve("b");
        this.socat = socat;
    }

    static PtyPair open() throws IOException, InterruptedException {
        RequiredTools.require("the serial tests (a pty pair)", new RequiredTools.Tool("socat", "socat"));
        Path dir = Files.createTempDirectory("ptypair");
        Process p = new ProcessBuilder("socat", "pty,raw,echo=0,link=" + dir.resolve("a") + ",mode=600",
                "pty,raw,echo=0,link=" + dir.resolve("b") + ",mode=600")
                .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        while (!(Files.exists(dir.resolve("a")) && Files.exists(dir.resolve("b")))) {
            if (System.nanoTime() > end || !p.isAlive()) {
                p.destroyForcibly();
                fail("socat did not make the pty pair in " + dir);
            }
            Thread.sleep(10);
        }
        return new PtyPair(dir, p);
    }

    /** Ends socat: both ends of the pair go away. */
    void kill() throws InterruptedException {
        socat.destroy();
        socat.waitFor(5, TimeUnit.SECONDS);
    }

    @Override
    public void close() throws Exception {
        kill();
        Files.deleteIfExists(a);
        Files.deleteIfExists(b);
        Files.deleteIfExists(dir);
    }
}
