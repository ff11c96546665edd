package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ThreadLocalRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.modules.it.Workspace;
import macs.ofai.learning.modules.management.ModuleManager;

/**
 * A loopback-only module's callbacks reach loopback only (issue 28, item 6): {@code
 * partition(stub, ...)} made such a module open a connection to any address the caller's stub
 * named. In a network namespace whose host has the address 10.0.10.2, the registry, the
 * ApplicationSpacesModule and the PartitioningModule serve plain RMI on 127.0.0.1; a caller hands
 * the PartitioningModule the ApplicationSpacesModule's stub rewritten to name 10.0.10.2, where it
 * listens: the module refuses to connect there.
 */
class LoopbackCallbacksTest {

    @Test
    @Timeout(300)
    void aStubNamingAnotherAddressSendsTheModuleNowhere(@TempDir Path dir) throws Exception {
        String why = NetworkNamespaces.unavailable();
        ExternalTools.require(why == null, "network namespaces (" + why + "; they need root)", "iproute2");
        Workspace.create(dir);
        int port = 20_000 + ThreadLocalRandom.current().nextInt(10_000);
        try (NetworkNamespaces net = NetworkNamespaces.onSubnet("10.0.10.", "host")) {
            assertEquals("10.0.10.2", net.host("host").address());
            List<String> opts = List.of("-Djava.rmi.server.hostname=127.0.0.1", "-Dmacs.rmi.registryPort=" + port);
            try (JavaProcess registry = registry(net, dir, opts, port);
                    JavaProcess asm = start(net, dir, opts, "ApplicationSpacesModuleEmpty.xml");
                    JavaProcess pm = start(net, dir, opts, "PartitioningModule.xml");
                    JavaProcess probe = new JavaProcess("probe", dir, net.in("host"), opts,
                            StubRedirectProbe.class.getName(), Integer.toString(port), "10.0.10.2")) {
                assertEquals(0, probe.awaitExit(120_000), probe.output());
                String out = probe.output();
                System.out.println("LoopbackCallbacksTest: " + out.lines().filter(l -> l.startsWith("partition:")
                        || l.startsWith("connection:")).toList());
                assertTrue(out.contains("connection: no"), "the module connected to the stub's address:\n" + out
                        + "\n----- module\n" + pm.output());
                assertTrue(out.contains("partition: refused") && out.contains("calls loopback endpoints only"), out);
            }
        }
    }

    private static JavaProcess registry(NetworkNamespaces net, Path dir, List<String> opts, int port) throws Exception {
        JavaProcess r = new JavaProcess("registry", dir, net.in("host"), opts, ModuleManager.class.getName(), "--registry",
                "127.0.0.1:" + port);
        r.awaitLine(l -> l.startsWith("registry running at"), 60_000);
        return r;
    }

    private static JavaProcess start(NetworkNamespaces net, Path dir, List<String> opts, String config) throws Exception {
        JavaProcess p = new JavaProcess(config, dir, net.in("host"), opts, ModuleManager.class.getName(),
                Workspace.config(dir, config).toString());
        p.awaitLine(l -> l.startsWith("bound //"), 120_000);
        return p;
    }
}
