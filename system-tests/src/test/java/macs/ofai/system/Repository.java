package macs.ofai.system;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

/** The checkout the tests run in, and copies of it. */
final class Repository {

    private Repository() {
    }

    /** The repository root: system property macs.root, else the first parent of user.dir with bin/test. */
    static Path root() {
        String r = System.getProperty("macs.root");
        if (r != null && Files.isRegularFile(Path.of(r, "bin/test"))) {
            return Path.of(r).toAbsolutePath().normalize();
        }
        Path p = Path.of(System.getProperty("user.dir")).toAbsolutePath();
        while (p != null && !Files.isRegularFile(p.resolve("bin/test"))) {
            p = p.getParent();
        }
        if (p == null) {
            throw new IllegalStateException("cannot find the repository root above " + System.getProperty("user.dir"));
        }
        return p;
    }

    /**
     * The source files of the checkout: those git tracks (and untracked ones it does not ignore)
     * where git answers, else every file but build outputs.
     */
    static List<Path> sourceFiles() throws IOException, InterruptedException {
        Path root = root();
        if (Files.isDirectory(root.resolve(".git")) || Files.isRegularFile(root.resolve(".git"))) {
            Process p = new ProcessBuilder("git", "-C", root.toString(), "ls-files", "-z", "--cached", "--others",
                    "--exclude-standard").redirectErrorStream(false).start();
            byte[] out = p.getInputStream().readAllBytes();
            if (p.waitFor(60, TimeUnit.SECONDS) && p.exitValue() == 0) {
                List<Path> files = new ArrayList<>();
                for (String f : new String(out, StandardCharsets.UTF_8).split("\0")) {
                    if (!f.isEmpty() && Files.isRegularFile(root.resolve(f))) {
                        files.add(Path.of(f));
                    }
                }
                return files;
            }
        }
        try (Stream<Path> s = Files.walk(root)) {
            return s.filter(Files::isRegularFile).map(root::relativize)
                    .filter(f -> !f.toString().contains("target/") && !f.startsWith(".git") && !f.startsWith("var"))
                    .toList();
        }
    }

    /** Copies the source files of the checkout into {@code dir} (modes kept, so scripts stay executable). */
    static Path copy(Path dir) throws IOException, InterruptedException {
        Path root = root();
        for (Path f : sourceFiles()) {
            Path t = dir.resolve(f.toString());
            Files.createDirectories(t.getParent());
            try {
                Files.copy(root.resolve(f), t, StandardCopyOption.COPY_ATTRIBUTES);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return dir;
    }
}
