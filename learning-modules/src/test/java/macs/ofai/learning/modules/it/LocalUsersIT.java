package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * Loopback is not a trust boundary on a shared machine (issue 28, item 5): another local user
 * could list the registry, add, and rebind a module's name to a fake of their own. Now a module
 * and the registry on loopback serve only their own user's connections: {@code setpriv
 * --reuid=nobody} gets no JRMP acknowledgement on either port (so no list, add or rebind), the
 * module's log says so once per interval, and the owner is served as before.
 */
class LocalUsersIT {

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @AfterEach
    void stop() {
        if (procs != null) {
            procs.close();
        }
    }

    /**
     * Opens a TCP connection to {@code port} as {@code user} (null: as this process's user), sends
     * JRMP's handshake and returns the bytes the server answers within 3 s, in hex: a server that
     * serves answers with ProtocolAck (4e) and the client's host.
     */
    private static String jrmpAckAs(String user, int port) throws Exception {
        String script = "exec 3<>/dev/tcp/127.0.0.1/" + port + " || exit 3; printf 'JRMI\\000\\002\\113' >&3;"
                + " timeout 3 cat <&3 | od -An -tx1 | tr -d ' \\n'";
        List<String> cmd = new ArrayList<>();
        if (user != null) {
            cmd.addAll(List.of("setpriv", "--reuid=" + user, "--regid=nogroup", "--clear-groups"));
        }
        cmd.addAll(List.of("bash", "-c", script));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
        assertTrue(p.waitFor(20, TimeUnit.SECONDS), out);
        return out;
    }

    private int modulePort(ApplicationSpacesModuleInterface stub) {
        Matcher m = Pattern.compile("127\\.0\\.0\\.1:(\\d+)").matcher(stub.toString());
        assertTrue(m.find(), stub.toString());
        return Integer.parseInt(m.group(1));
    }

    @Test
    void anotherUserIsRefusedBeforeAnythingIsRead() throws Exception {
        boolean root = "root".equals(System.getProperty("user.name"));
        boolean tools = Files.isExecutable(Path.of("/usr/bin/setpriv")) || Files.isExecutable(Path.of("/bin/setpriv"));
        if (!(root && tools) && "true".equals(System.getenv("CI"))) {
            fail("CI=true: this test needs root and util-linux's setpriv");
        }
        assumeTrue(root && tools, "needs root and util-linux's setpriv (to act as user nobody): skipped");
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        ModuleProcesses.Launched registry = procs.startRegistry();
        ModuleProcesses.Launched asm = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        ApplicationSpacesModuleInterface stub = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port()
                + "/ApplicationSpacesModule").lookup(ApplicationSpacesModuleInterface.class);
        int modulePort = modulePort(stub);

        // the owner is served: ProtocolAck 0x4e
        assertTrue(jrmpAckAs(null, procs.port()).startsWith("4e"), "the registry does not serve its own user");
        assertTrue(jrmpAckAs(null, modulePort).startsWith("4e"), "the module does not serve its own user");
        // another user gets nothing: no list, lookup, add or rebind is possible without the acknowledgement
        for (int port : new int[] {procs.port(), modulePort}) {
            String answer = jrmpAckAs("nobody", port);
            assertEquals("", answer, "port " + port + " answered user nobody: " + answer);
        }
        ModuleProcesses.await("the refusals logged", java.time.Duration.ofSeconds(10),
                () -> registry.output().contains("belongs to uid 65534") && asm.output().contains("belongs to uid 65534"));
        // and the owner still adds and reads
        stub.addTrajectorySet("space", TestSets.of("owner", 2, 10));
        assertEquals(1, stub.getNumberOfTrajectorySets("space"));
        assertEquals(List.of("ApplicationSpacesModule"), List.of(RmiEndpoints.registryAt(
                RmiEndpoints.RegistryAddress.parse("127.0.0.1:" + procs.port())).list()));
        System.out.println("LocalUsersIT: user nobody got no JRMP acknowledgement from the registry (port "
                + procs.port() + ") nor the module (port " + modulePort + "); the owner was served");
    }
}
