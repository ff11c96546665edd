package macs.ofai.robot.kurt2;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Locale;

/**
 * Loads the SocketCAN shim {@code libkurt2can.so} from the jar: the build places it as the resource
 * {@code /native/linux-x86_64/libkurt2can.so} (for this OS and architecture), and it is copied to a
 * temporary file and loaded from there, so no library path has to be set. The system property
 * {@code kurt2.native.library} names a file to load instead.
 */
public final class NativeLibrary {
    /** The resource directory for this platform, e.g. "native/linux-x86_64". */
    public static final String RESOURCE_DIR = "native/" + platform();
    /** The library's file name. */
    public static final String LIBRARY = "libkurt2can.so";

    private static volatile boolean loaded;
    private static Throwable failure;

    private NativeLibrary() {
    }

    static String platform() {
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        String arch = System.getProperty("os.arch", "").toLowerCase(Locale.ROOT);
        String o = os.contains("linux") ? "linux" : os.replaceAll("[^a-z0-9]", "");
        String a = switch (arch) {
            case "amd64", "x86_64" -> "x86_64";
            case "aarch64", "arm64" -> "aarch64";
            default -> arch.replaceAll("[^a-z0-9_]", "");
        };
        return o + "-" + a;
    }

    /**
     * Loads the shim once.
     *
     * @throws UnsatisfiedLinkError naming the resource when the jar has none for this platform or
     *                              it cannot be loaded
     */
    public static synchronized void load() {
        if (loaded) {
            return;
        }
        if (failure != null) {
            throw linkError("the SocketCAN shim failed to load earlier: " + failure.getMessage(), failure);
        }
        try {
            String explicit = System.getProperty("kurt2.native.library");
            if (explicit != null) {
                System.load(Path.of(explicit).toAbsolutePath().toString());
            } else {
                System.load(extract().toString());
            }
            loaded = true;
        } catch (IOException | UnsatisfiedLinkError e) {
            failure = e;
            throw linkError("cannot load the SocketCAN shim /" + RESOURCE_DIR + "/" + LIBRARY + ": " + e.getMessage(), e);
        }
    }

    private static UnsatisfiedLinkError linkError(String message, Throwable cause) {
        UnsatisfiedLinkError e = new UnsatisfiedLinkError(message);
        e.initCause(cause);
        return e;
    }

    private static Path extract() throws IOException {
        String resource = "/" + RESOURCE_DIR + "/" + LIBRARY;
        try (InputStream in = NativeLibrary.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IOException("no resource " + resource + " in the class path (the shim is built for "
                        + "linux-x86_64 by the Maven build; this JVM runs on " + platform() + ")");
            }
            Path file = Files.createTempFile("libkurt2can", ".so");
            file.toFile().deleteOnExit();
            Files.copy(in, file, StandardCopyOption.REPLACE_EXISTING);
            return file;
        }
    }
}
