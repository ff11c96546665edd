package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.lang.invoke.MethodType;
import java.lang.reflect.Method;
import java.lang.reflect.Proxy;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.rmi.registry.LocateRegistry;
import java.rmi.registry.Registry;
import java.rmi.server.RemoteObjectInvocationHandler;
import java.rmi.server.RemoteRef;
import java.security.DigestOutputStream;
import java.security.MessageDigest;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import evil.Payload;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * A serialised object of a class outside the filter, sent to the registry and to a module, is
 * rejected and never instantiated (DESIGN.md 9); the same object sent to a registry without the
 * filter is instantiated (so the test can tell).
 */
class SerialFilterIT {

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @BeforeEach
    void start() throws IOException {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
    }

    @AfterEach
    void stop() {
        procs.close();
    }

    @Test
    void theRegistryRejectsAndNeverInstantiates() throws Exception {
        procs.startRegistry();
        Registry registry = LocateRegistry.getRegistry("127.0.0.1", procs.port());
        Path marker = dir.resolve("registry-marker");
        RemoteException e = assertThrows(RemoteException.class, () -> registry.bind("evil", new Payload(marker)));
        assertTrue(describe(e).contains("REJECTED"), describe(e));
        assertFalse(Files.exists(marker), "the payload was instantiated in the registry");
        assertEquals(List.of(), List.of(registry.list()), "the registry still answers and bound nothing");
    }

    @Test
    void aRegistryWithoutTheFilterWouldInstantiateIt() throws Exception {
        int port = ModuleProcesses.freePort();
        ModuleProcesses.Launched plain = procs.launch("plain-registry", PlainRegistry.class.getName(), String.valueOf(port));
        ModuleProcesses.awaitOutput(plain, "registry running", Duration.ofSeconds(30));
        Path marker = dir.resolve("plain-marker");
        Registry registry = LocateRegistry.getRegistry("127.0.0.1", port);
        try {
            registry.bind("evil", new Payload(marker));
        } catch (RemoteException expected) {
            // it may or may not bind: what matters is that it was read
        }
        ModuleProcesses.await("the control's marker", Duration.ofSeconds(10), () -> Files.exists(marker));
    }

    @Test
    void aModuleRejectsAndNeverInstantiates() throws Exception {
        procs.startRegistry();
        procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        ApplicationSpacesModuleInterface module = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port()
                + "/ApplicationSpacesModule").lookup(ApplicationSpacesModuleInterface.class);
        Method add = ApplicationSpacesModuleInterface.class.getMethod("addTrajectorySet", String.class,
                TrajectorySet.class);

        // control: the raw call with a proper set works (the hash and marshalling are right)
        TrajectorySet ok = new TrajectorySet("ok");
        ok.add(GenericTrajectory.ofDoubles("c", new long[] {0, 1}, new double[] {1, 2}));
        rawCall(module, add, "space", ok);
        assertEquals(1, module.getNumberOfTrajectorySets("space"));

        Path marker = dir.resolve("module-marker");
        Exception direct = assertThrows(Exception.class, () -> rawCall(module, add, "space", new Payload(marker)));
        assertTrue(describe(direct).contains("REJECTED"), describe(direct));
        List<Object> nested = new ArrayList<>(List.of("harmless", new Payload(marker)));
        Exception deep = assertThrows(Exception.class, () -> rawCall(module, add, "space", nested));
        assertTrue(describe(deep).contains("REJECTED"), describe(deep));
        assertFalse(Files.exists(marker), "the payload was instantiated in the module");
        assertEquals(1, module.getNumberOfTrajectorySets("space"), "the module still answers, unchanged");
    }

    @Test
    void registryAndModuleListenOnLoopbackOnly() throws Exception {
        procs.startRegistry();
        procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        ApplicationSpacesModuleInterface module = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port()
                + "/ApplicationSpacesModule").lookup(ApplicationSpacesModuleInterface.class);
        String ref = module.toString(); // Proxy[..., RemoteObjectInvocationHandler[UnicastRef2 [liveRef: [endpoint:[host:port]...
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("127\\.0\\.0\\.1:(\\d+)").matcher(ref);
        assertTrue(m.find(), ref);
        int modulePort = Integer.parseInt(m.group(1));
        java.net.InetAddress other = null;
        for (var nif : java.util.Collections.list(java.net.NetworkInterface.getNetworkInterfaces())) {
            for (var a : java.util.Collections.list(nif.getInetAddresses())) {
                if (!a.isLoopbackAddress() && a instanceof java.net.Inet4Address) {
                    other = a;
                }
            }
        }
        org.junit.jupiter.api.Assumptions.assumeTrue(other != null, "this machine has no address but loopback");
        for (int port : new int[] {procs.port(), modulePort}) {
            try (java.net.Socket s = new java.net.Socket()) {
                java.net.InetAddress a = other;
                assertThrows(java.net.ConnectException.class, () -> s.connect(new java.net.InetSocketAddress(a, port), 2000),
                        "port " + port + " answers on " + a);
            }
            try (java.net.Socket s = new java.net.Socket()) {
                s.connect(new java.net.InetSocketAddress("127.0.0.1", port), 2000); // and it does listen on loopback
            }
        }
    }

    /** Calls {@code m} on {@code stub} with arguments of any class, as a hostile client can. */
    static Object rawCall(Remote stub, Method m, Object... args) throws Exception {
        RemoteRef ref = ((RemoteObjectInvocationHandler) Proxy.getInvocationHandler(stub)).getRef();
        return ref.invoke(stub, m, args, methodHash(m));
    }

    /** The RMI method hash: the first 8 bytes (little end first) of SHA-1 over writeUTF(name + descriptor). */
    static long methodHash(Method m) throws Exception {
        MessageDigest md = MessageDigest.getInstance("SHA");
        try (DataOutputStream out = new DataOutputStream(new DigestOutputStream(new ByteArrayOutputStream(), md))) {
            out.writeUTF(m.getName() + MethodType.methodType(m.getReturnType(), m.getParameterTypes())
                    .toMethodDescriptorString());
        }
        byte[] h = md.digest();
        long hash = 0;
        for (int i = 0; i < Math.min(8, h.length); i++) {
            hash += ((long) (h[i] & 0xFF)) << (i * 8);
        }
        return hash;
    }

    static String describe(Throwable t) {
        StringBuilder b = new StringBuilder();
        for (Throwable c = t; c != null; c = c.getCause()) {
            b.append(c).append(" <- ");
        }
        return b.toString();
    }
}
