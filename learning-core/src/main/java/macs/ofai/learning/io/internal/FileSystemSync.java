package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Makes tens of thousands of new files and folders durable with one {@code syncfs(2)} of the
 * file system that holds them, instead of one force each.
 *
 * <p>Writing a module's {@code _new} creates a folder for every set and every trajectory:
 * 170,000 for 10,000 sets of 16. Forcing each of them costs a device cache flush, which even 256
 * at once share only so far (11 s of a 20 s write on this project's test machine), while one
 * {@code syncfs} writes everything the file system holds unwritten and flushes the device once.
 * Java has no call for it, so this runs {@code sync --file-system FOLDER} (GNU coreutils, Linux);
 * its exit status reports a write-back error since Linux 5.8.
 *
 * <p>Used only where it is sound and pays: on Linux, for at least {@link #threshold()} targets,
 * where the folders and files to force lie below a few top folders none of which holds a mount
 * point (so each top folder's file system is all of it), and {@code sync} is found and succeeds
 * for each of those file systems. Otherwise — and after any failure — the caller forces each
 * target as before, which reports a failing one by name. The price: a file-system sync also
 * writes what other programs left unwritten on that file system.
 *
 * <p>System properties: {@code macs.storage.fileSystemSyncAt} (the threshold; default 4096; 0
 * or less turns this off), {@code macs.storage.syncCommand} (default {@code sync}).
 */
public final class FileSystemSync {
    private FileSystemSync() {
    }

    /** The least number of targets for which a file-system sync is tried. */
    public static int threshold() {
        return Integer.getInteger("macs.storage.fileSystemSyncAt", 4096);
    }

    /**
     * Tries to make every target durable by syncing the file systems that hold them; true where
     * that was done and succeeded, false where the caller must force each target.
     */
    static boolean syncAll(Collection<Forces.Target> targets) {
        return syncAll(targets, threshold(), System.getProperty("macs.storage.syncCommand", "sync"));
    }

    /** As {@link #syncAll(Collection)}, with the threshold and the command given. */
    static boolean syncAll(Collection<Forces.Target> targets, int at, String command) {
        if (at <= 0 || targets.size() < at || !System.getProperty("os.name", "").equals("Linux")) {
            return false;
        }
        try {
            List<Path> tops = tops(targets);
            List<String> mounts = mountPoints();
            Map<Object, Path> byDevice = new LinkedHashMap<>();
            for (Path top : tops) {
                String prefix = top.toString().endsWith("/") ? top.toString() : top + "/";
                for (String m : mounts) {
                    if (m.startsWith(prefix)) {
                        return false; // another file system lies below: its targets would be missed
                    }
                }
                Object dev = Files.getAttribute(top, "unix:dev", LinkOption.NOFOLLOW_LINKS);
                byDevice.putIfAbsent(dev, top);
            }
            for (Path one : byDevice.values()) {
                if (!sync(one, command)) {
                    return false;
                }
            }
            return true;
        } catch (IOException | RuntimeException e) {
            return false;
        }
    }

    /** The targets none of whose ancestors is a target, as absolute paths. */
    static List<Path> tops(Collection<Forces.Target> targets) {
        Set<String> all = new HashSet<>(targets.size() * 2);
        List<String> paths = new ArrayList<>(targets.size());
        for (Forces.Target t : targets) {
            String s = t.path().toAbsolutePath().normalize().toString();
            if (all.add(s)) {
                paths.add(s);
            }
        }
        List<Path> tops = new ArrayList<>();
        for (String s : paths) {
            boolean covered = false;
            for (int i = s.lastIndexOf('/'); i > 0; i = s.lastIndexOf('/', i - 1)) {
                if (all.contains(s.substring(0, i))) {
                    covered = true;
                    break;
                }
            }
            if (!covered) {
                tops.add(Path.of(s));
            }
        }
        return tops;
    }

    /** The mount points of this process's mount namespace ({@code /proc/self/mountinfo}, field 5). */
    static List<String> mountPoints() throws IOException {
        List<String> out = new ArrayList<>();
        for (String line : Files.readAllLines(Path.of("/proc/self/mountinfo"), StandardCharsets.UTF_8)) {
            String[] f = line.split(" ");
            if (f.length > 4) {
                out.add(unescape(f[4]));
            }
        }
        return out;
    }

    /** Mount points escape space, tab, line feed and backslash as three octal digits. */
    private static String unescape(String s) {
        if (s.indexOf('\\') < 0) {
            return s;
        }
        StringBuilder b = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '\\' && i + 3 < s.length()) {
                try {
                    b.append((char) Integer.parseInt(s.substring(i + 1, i + 4), 8));
                    i += 3;
                    continue;
                } catch (NumberFormatException e) {
                    // not an escape: keep the backslash
                }
            }
            b.append(c);
        }
        return b.toString();
    }

    private static boolean sync(Path onFileSystem, String command) {
        Process p;
        try {
            p = new ProcessBuilder(command, "--file-system", onFileSystem.toString())
                    .redirectErrorStream(true)
                    .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                    .redirectInput(ProcessBuilder.Redirect.from(new java.io.File("/dev/null")))
                    .start();
        } catch (IOException e) {
            return false; // no sync command: force each
        }
        // like a force, a sync is waited for to its end; an interrupt is passed on afterwards
        boolean interrupted = false;
        while (true) {
            try {
                p.waitFor();
                break;
            } catch (InterruptedException e) {
                interrupted = true;
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
        return p.exitValue() == 0;
    }
}
