package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.server.UnicastRemoteObject;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.PartitioningModuleInterface;

/**
 * Hostile peers against a running module (its own JVM, -Xmx256m, real RMI): issue 10's
 * deserialisation denial of service and outbound connections on a client's word.
 *
 * <ul>
 * <li>40 requests each claiming an array and then sending nothing pin no memory worth the name,
 * are closed by the module's read timeout, and a real client's add succeeds meanwhile;</li>
 * <li>SerialDOS payloads (nested HashSets of depth 45) are refused before their hashing starts, so
 * the module's CPU stays idle after them;</li>
 * <li>a stub in an argument whose type is no remote interface makes the module connect nowhere,
 * nor one of the wrong remote type where an interface takes a stub.</li>
 * </ul>
 */
class RmiAttackIT {
    private static final int ATTACKERS = 40;

    @TempDir
    Path dir;

    private ModuleProcesses procs;
    private ModuleProcesses.Launched module;
    private ApplicationSpacesModuleInterface asm;
    private final List<Jrmp.Sent> open = new ArrayList<>();

    @BeforeEach
    void start() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.jvmOptions().add("-Dsun.rmi.transport.tcp.readTimeout=4000");
        procs.startRegistry();
        module = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        asm = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    @AfterEach
    void stop() throws IOException {
        for (Jrmp.Sent s : open) {
            s.close();
        }
        procs.close();
    }

    private long addHash() throws Exception {
        return SerialFilterIT.methodHash(ApplicationSpacesModuleInterface.class.getMethod("addTrajectorySet",
                String.class, TrajectorySet.class));
    }

    /** Heap in use by the module after a full collection, in bytes (jcmd GC.heap_info). */
    private long heapUsed() throws Exception {
        long pid = module.process().pid();
        run(jcmd(), Long.toString(pid), "GC.run");
        String info = run(jcmd(), Long.toString(pid), "GC.heap_info");
        Matcher m = Pattern.compile("used (\\d+)K").matcher(info);
        long used = 0;
        while (m.find()) {
            used = Math.max(used, Long.parseLong(m.group(1)) * 1024);
        }
        assertTrue(used > 0, info);
        return used;
    }

    /** The module's CPU time (user + system) in seconds, from /proc. */
    private double cpuSeconds() throws IOException {
        String stat = Files.readString(Path.of("/proc/" + module.process().pid() + "/stat"));
        String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
        return (Long.parseLong(f[11]) + Long.parseLong(f[12])) / 100.0; // utime, stime in clock ticks (100 Hz)
    }

    private static String jcmd() {
        return Path.of(System.getProperty("java.home"), "bin", "jcmd").toString();
    }

    private static String run(String... cmd) throws Exception {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes());
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), String.join(" ", cmd));
        return out;
    }

    @Test
    void claimsOfArraysThatNeverArrivePinNoMemoryAndTimeOut() throws Exception {
        Jrmp.Target target = Jrmp.Target.of(asm);
        long before = heapUsed();
        int bytes = 0;
        for (int length : new int[] {1_000_000, 65_536}) {
            byte[] call = Jrmp.call(target, addHash(), "space", new double[length]);
            int cut = Jrmp.afterFirstArrayLength(call, length);
            for (int i = 0; i < ATTACKERS / 2; i++) {
                Jrmp.Sent s = Jrmp.send(target, call, cut);
                open.add(s);
                bytes = s.bytes();
            }
        }
        // the claims are in; a real client adds meanwhile
        TrajectorySet real = TestSets.of("real", 4, 2000);
        asm.addTrajectorySet("space", real);
        assertEquals(real, asm.getTrajectorySet("space", "real"));
        long during = heapUsed();
        System.out.printf("RmiAttackIT: %d connections of %d bytes each claiming arrays: module heap %d MiB before,"
                + " %d MiB during the attack (after a full GC)%n", open.size(), bytes, before >> 20, during >> 20);
        assertTrue(during - before < 48L << 20, ATTACKERS + " connections of " + bytes + " bytes each claiming arrays hold "
                + ((during - before) >> 20) + " MiB of the module's heap (before " + (before >> 20) + " MiB)\n" + procs.allOutput());
        // the read timeout (4 s here, 30 s by default) closes the silent connections
        long t0 = System.nanoTime();
        for (Jrmp.Sent s : open) {
            s.socket().setSoTimeout(30_000);
            InputStream in = s.socket().getInputStream();
            try {
                while (in.read() >= 0) {
                    // the module's answer (an exception), then the end of the stream
                }
            } catch (SocketTimeoutException e) {
                throw new AssertionError("the module kept a silent connection open for 30 s", e);
            } catch (IOException e) {
                // reset by the module: closed as well
            }
        }
        System.out.printf("RmiAttackIT: the module closed all silent connections within %.1f s%n",
                (System.nanoTime() - t0) / 1e9);
        assertTrue(module.process().isAlive(), procs.allOutput());
        assertEquals(1, asm.getNumberOfTrajectorySets("space"));
    }

    /**
     * Issue 28, item 4: each call's bound held, but 200 connections of 95 bytes each claiming a
     * {@code double[65536]} held 217 MiB, and 400–450 gave OutOfMemoryError in a 256 MiB module.
     * The claims of all calls together are bounded now: the module lives, logs the refusals, and
     * a member's add is served during the attack.
     */
    @Test
    void claimsInBulkAreBoundedTogetherAndAMemberIsServed() throws Exception {
        Jrmp.Target target = Jrmp.Target.of(asm);
        long before = heapUsed();
        byte[] call = Jrmp.call(target, addHash(), "space", new double[65_536]);
        int cut = Jrmp.afterFirstArrayLength(call, 65_536);
        int bytes = 0;
        int sent = 0;
        for (int i = 0; i < 450; i++) {
            try {
                Jrmp.Sent s = Jrmp.send(target, call, cut);
                open.add(s);
                bytes = s.bytes();
                sent++;
            } catch (IOException e) {
                // refused at once: fine
            }
        }
        Thread.sleep(3000); // the module reads what it was sent
        long pinned = heapUsed();
        System.out.printf("RmiAttackIT: %d of 450 claims sent; module heap %d MiB 3 s later%n", sent, pinned >> 20);
        TrajectorySet real = TestSets.of("member", 4, 2000);
        asm.addTrajectorySet("space", real);
        assertEquals(real, asm.getTrajectorySet("space", "member"));
        long during = heapUsed();
        System.out.printf("RmiAttackIT: 450 connections of %d bytes each claiming a double[65536]: module heap %d MiB"
                + " before, %d MiB during (after a full GC); a member's add was served%n", bytes, before >> 20, during >> 20);
        assertTrue(module.process().isAlive(), procs.allOutput());
        String output = module.output();
        assertFalse(output.contains("OutOfMemoryError"), output);
        assertTrue(output.contains("calls in flight hold"), "the refusals are not logged:\n" + output);
        assertTrue(output.lines().filter(l -> l.contains("calls in flight hold")).count() < 60,
                "the refusals are logged one by one");
        // while the claims are open (the read timeout, 4 s here, closes them later) they hold at most the budget
        assertTrue(pinned - before < 110L << 20, "the claims hold " + ((pinned - before) >> 20) + " MiB");
    }

    @Test
    void serialDosIsRefusedBeforeItsHashingStarts() throws Exception {
        Jrmp.Target target = Jrmp.Target.of(asm);
        byte[] call = Jrmp.call(target, addHash(), "space", Jrmp.serialDos(45));
        assertTrue(call.length < 8000, "a payload of " + call.length + " bytes");
        double cpu0 = cpuSeconds();
        for (int i = 0; i < 8; i++) {
            open.add(Jrmp.send(target, call, call.length));
        }
        for (Jrmp.Sent s : open) {
            s.close(); // the client is gone, as in the issue
        }
        open.clear();
        Thread.sleep(5000);
        double used = cpuSeconds() - cpu0;
        System.out.printf("RmiAttackIT: 8 SerialDOS payloads of %d bytes (depth 45): %.2f s of module CPU in 5 s%n",
                call.length, used);
        assertTrue(used < 2.5, "the module spent " + used + " s of CPU in the 5 s after 8 SerialDOS payloads");
        asm.addTrajectorySet("space", TestSets.of("after", 2, 100));
        assertEquals(1, asm.getNumberOfTrajectorySets("space"));
    }

    /** Exports a bait in this JVM on a free port, then puts a listener on that port: the stub names the listener. */
    private static Object baitStubAt(ServerSocket[] listener) throws Exception {
        int port = ModuleProcesses.freePort();
        Bait bait = new Bait.Impl();
        Object stub = UnicastRemoteObject.exportObject(bait, port);
        UnicastRemoteObject.unexportObject(bait, true);
        ServerSocket s = new ServerSocket();
        s.setReuseAddress(true);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (true) {
            try {
                s.bind(new java.net.InetSocketAddress(InetAddress.getLoopbackAddress(), port));
                break;
            } catch (java.net.BindException e) {
                if (System.nanoTime() > end) {
                    throw e;
                }
                Thread.sleep(100);
            }
        }
        s.setSoTimeout(6000);
        listener[0] = s;
        return stub;
    }

    private static void noConnectionArrives(ServerSocket listener) throws IOException {
        try (listener) {
            Socket c = listener.accept();
            c.close();
            throw new AssertionError("the module connected out to the stub's endpoint " + listener.getLocalPort());
        } catch (SocketTimeoutException expected) {
            // nothing came within 6 s
        }
    }

    @Test
    void aStubWhereNoRemoteIsTakenConnectsNowhere() throws Exception {
        ServerSocket[] listener = new ServerSocket[1];
        Object stub = baitStubAt(listener);
        Exception e = assertThrows(Exception.class, () -> SerialFilterIT.rawCall(asm,
                ApplicationSpacesModuleInterface.class.getMethod("addTrajectorySet", String.class, TrajectorySet.class),
                "space", stub));
        assertTrue(SerialFilterIT.describe(e).contains("REJECTED"), SerialFilterIT.describe(e));
        noConnectionArrives(listener[0]);
    }

    @Test
    void aStubOfTheWrongTypeWhereAnInterfaceTakesOneConnectsNowhere() throws Exception {
        procs.startModule(Workspace.config(dir, "PartitioningModule.xml"));
        PartitioningModuleInterface pm = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + procs.port() + "/GraphPartitioner")
                .lookup(PartitioningModuleInterface.class);
        ServerSocket[] listener = new ServerSocket[1];
        Object stub = baitStubAt(listener);
        Exception e = assertThrows(Exception.class, () -> SerialFilterIT.rawCall(pm,
                PartitioningModuleInterface.class.getMethod("partition", ApplicationSpacesModuleInterface.class, String.class),
                stub, "space"));
        assertTrue(SerialFilterIT.describe(e).contains("REJECTED"), SerialFilterIT.describe(e));
        noConnectionArrives(listener[0]);
        // the stub the interface does take is accepted: the module partitions through it
        asm.addTrajectorySet("space", TestSets.of("a", 2, 50));
        asm.addTrajectorySet("space", TestSets.of("b", 2, 50));
        pm.partition(asm, "space");
        assertTrue(asm.getStatus("space").partitioners().containsKey("GraphPartitioner"), asm.getStatus("space").toString());
    }
}
