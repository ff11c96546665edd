package macs.ofai.robot.kurt2.guest;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/** Helpers of the guest-side tests. */
@SuppressWarnings("try")
final class GuestSupport {
    static final String IFACE = "vcan0";

    private GuestSupport() {
    }

    /** These tests only make sense in the guest (KURT2_GUEST=1, set by ci/guest-run.sh). */
    static void requireGuest() {
        assumeTrue("1".equals(System.getenv("KURT2_GUEST")), "runs only in the qemu guest (GuestSocketCanIT)");
    }

    /** A child process whose stdout lines are collected. */
    static final class Child implements AutoCloseable {
        final Process process;
        final List<String> lines = new ArrayList<>();
        private final Thread reader;

        Child(List<String> command) throws IOException {
            process = new ProcessBuilder(command).redirectErrorStream(true).start();
            reader = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8))) {
                    for (String l; (l = r.readLine()) != null; ) {
                        synchronized (lines) {
                            lines.add(l);
                            lines.notifyAll();
                        }
                    }
                } catch (IOException e) {
                    // the process ended
                }
            });
            reader.setDaemon(true);
            reader.start();
        }

        /** Waits for a line starting with {@code prefix}; the line, or null after {@code millis}. */
        String await(String prefix, long millis) throws InterruptedException {
            long end = System.currentTimeMillis() + millis;
            synchronized (lines) {
                while (true) {
                    for (String l : lines) {
                        if (l.startsWith(prefix)) {
                            return l;
                        }
                    }
                    long left = end - System.currentTimeMillis();
                    if (left <= 0) {
                        return null;
                    }
                    lines.wait(left);
                }
            }
        }

        List<String> lines() {
            synchronized (lines) {
                return List.copyOf(lines);
            }
        }

        void send(String line) throws IOException {
            process.getOutputStream().write((line + "\n").getBytes(StandardCharsets.UTF_8));
            process.getOutputStream().flush();
        }

        @Override
        public void close() throws InterruptedException {
            process.destroy();
            process.waitFor();
            reader.join(1000);
        }
    }
}
