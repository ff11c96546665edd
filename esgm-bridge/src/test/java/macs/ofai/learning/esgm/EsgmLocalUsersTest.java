package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;

/**
 * An ESGM served on loopback serves only its own user (issue 28, item 5): another user of the
 * machine ({@code setpriv --reuid=nobody}) has its connection closed at once, before a byte is
 * read, where the owner's stays open for its request.
 */
class EsgmLocalUsersTest {

    /**
     * Connects to {@code port} as {@code user} (null: as this process's user) and waits up to 3 s
     * for the server to close the connection; returns {@code timeout}'s status: 124 where it was
     * still open, 0 where the server closed it.
     */
    private static int heldOpenAs(String user, int port) throws Exception {
        List<String> cmd = new ArrayList<>();
        if (user != null) {
            cmd.addAll(List.of("setpriv", "--reuid=" + user, "--regid=nogroup", "--clear-groups"));
        }
        cmd.addAll(List.of("bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/" + port + " || exit 3; timeout 3 cat <&3 >/dev/null"));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(20, TimeUnit.SECONDS), out);
        return p.exitValue();
    }

    @Test
    void anotherUserGetsNothing() throws Exception {
        boolean root = "root".equals(System.getProperty("user.name"));
        boolean setpriv = Files.isExecutable(Path.of("/usr/bin/setpriv"));
        ExternalTools.require(root && setpriv, "root and setpriv (to act as user nobody)", "util-linux");
        try (EsgmSimulator sim = EsgmSimulator.start(new LiftingSession().seed(3).script(true),
                "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null)) {
            assertEquals(124, heldOpenAs(null, sim.port()), "the ESGM closed its own user's connection");
            assertEquals(0, heldOpenAs("nobody", sim.port()), "the ESGM kept user nobody's connection open");
        }
    }
}
