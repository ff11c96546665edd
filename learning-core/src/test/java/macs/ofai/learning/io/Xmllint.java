package macs.ofai.learning.io;

import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/** Runs libxml2's xmllint, an independent validator; skips (or fails under CI) where it is missing. */
public final class Xmllint {
    /** The project's DTD folder (learning-core/../dtd). */
    public static final Path DTD_FOLDER = Path.of(System.getProperty("user.dir")).resolve("../dtd").normalize();

    private Xmllint() {
    }

    /** Skips the test, or fails it where CI=true, when xmllint cannot run. */
    public static void require() {
        boolean ok;
        try {
            ok = run(List.of("xmllint", "--version")).exit == 0;
        } catch (IOException e) {
            ok = false;
        }
        if (!ok) {
            if ("true".equals(System.getenv("CI"))) {
                fail("xmllint is missing (CI=true): install the Debian package libxml2-utils");
            }
            assumeTrue(false, "xmllint is missing (Debian package libxml2-utils)");
        }
    }

    /** The exit status and output of a command. */
    public record Result(int exit, String output) {
    }

    public static Result run(List<String> command) throws IOException {
        Process p = new ProcessBuilder(new ArrayList<>(command)).redirectErrorStream(true).start();
        try {
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            if (!p.waitFor(60, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException("timeout: " + command);
            }
            return new Result(p.exitValue(), out);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException(e);
        }
    }

    /** {@code xmllint --valid --nonet --noout --path <dtd folder> file…}: the DOCTYPE's DTD, found locally. */
    public static Result valid(List<Path> files) throws IOException {
        List<String> cmd = new ArrayList<>(List.of("xmllint", "--valid", "--nonet", "--noout", "--path",
                DTD_FOLDER.toString()));
        files.forEach(f -> cmd.add(f.toString()));
        return run(cmd);
    }

    /** {@code xmllint --dtdvalid dtd/GenericTrajectory.dtd --nonet --noout file…}. */
    public static Result dtdValid(List<Path> files) throws IOException {
        List<String> cmd = new ArrayList<>(List.of("xmllint", "--nonet", "--noout", "--dtdvalid",
                DTD_FOLDER.resolve("GenericTrajectory.dtd").toString()));
        files.forEach(f -> cmd.add(f.toString()));
        return run(cmd);
    }
}
