package macs.ofai.learning.modules.it;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;

/**
 * A copy of the repository's layout in a temporary folder: {@code config/} with the project's
 * config files unchanged, {@code dtd/}, and {@code demo/applicationSpacesModules/demo} (the
 * project's demo where it exists, else written from {@link DemoData}), so that the config files'
 * relative paths resolve inside the temporary folder and a test never writes into the checkout.
 */
public final class Workspace {

    private Workspace() {
    }

    /** The repository root: system property macs.root, else the first parent of user.dir with config/. */
    public static Path root() {
        String r = System.getProperty("macs.root");
        if (r != null && Files.isDirectory(Path.of(r, "config"))) {
            return Path.of(r).toAbsolutePath();
        }
        Path p = Path.of(System.getProperty("user.dir")).toAbsolutePath();
        while (p != null && !Files.isDirectory(p.resolve("config"))) {
            p = p.getParent();
        }
        if (p == null) {
            throw new IllegalStateException("cannot find the repository root (no config/ above " + System.getProperty("user.dir") + ")");
        }
        return p;
    }

    /** Copies config/ and dtd/ and provides the demo module under {@code dir}. */
    public static Path create(Path dir) throws IOException {
        Path root = root();
        copyTree(root.resolve("config"), dir.resolve("config"));
        copyTree(root.resolve("dtd"), dir.resolve("dtd"));
        Path demo = root.resolve("demo/applicationSpacesModules/demo");
        Path target = dir.resolve("demo/applicationSpacesModules/demo");
        if (Files.isDirectory(demo)) {
            copyTree(demo, target);
        } else {
            ApplicationSpacesModule m = DemoData.module();
            new ApplicationSpacesModuleFileWriter().write(m, target);
        }
        return dir;
    }

    /**
     * The database of the workspace's repository on {@code kind}: the shipped config's SQLite file
     * under var/, or a new PostgreSQL database the config is pointed at.
     */
    public static macs.ofai.learning.modules.repository.DatabaseLocation repositoryDatabase(Path dir, TestDatabase kind)
            throws IOException {
        if (kind == TestDatabase.SQLITE) {
            return macs.ofai.learning.modules.repository.DatabaseLocation.sqlite(dir.resolve("var/affordanceRepository"));
        }
        var l = kind.location(dir, "workspace");
        repositoryOn(dir, l);
        return l;
    }

    /**
     * Points config/AffordanceRepresentationRepository.xml inside {@code dir} at database
     * {@code l} (its other parameters kept); the password, if any, goes to a file in {@code dir}.
     */
    public static void repositoryOn(Path dir, macs.ofai.learning.modules.repository.DatabaseLocation l) throws IOException {
        Path file = config(dir, "AffordanceRepresentationRepository.xml");
        String xml = Files.readString(file);
        String replaced = xml.replaceFirst("(?s)\\s*<Parameter name=\"RepositoryLocation\">[^<]*</Parameter>\n",
                "\n" + java.util.regex.Matcher.quoteReplacement(TestDatabase.parameters(l, dir)));
        if (replaced.equals(xml)) {
            throw new IllegalStateException(file + " has no RepositoryLocation parameter to replace");
        }
        Files.writeString(file, replaced);
    }

    /** config/&lt;name&gt; inside {@code dir}. */
    public static Path config(Path dir, String name) {
        return dir.resolve("config").resolve(name);
    }

    static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            s.forEach(p -> {
                try {
                    Path t = to.resolve(from.relativize(p).toString());
                    if (Files.isDirectory(p)) {
                        Files.createDirectories(t);
                    } else {
                        Files.createDirectories(t.getParent());
                        Files.copy(p, t);
                    }
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            });
        }
    }
}
