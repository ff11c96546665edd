package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.modules.it.TlsProbe;
import macs.ofai.learning.modules.it.Workspace;
import macs.ofai.learning.modules.management.DeploymentCertificates;
import macs.ofai.learning.modules.management.ModuleManager;
import macs.ofai.learning.modules.repository.AffordanceQuery;

/**
 * The architecture across hosts over TLS (issue 11), on four Linux network namespaces joined by a
 * bridge, each a host with its own address: "learner" runs the registry, the ApplicationSpacesModule
 * and the learning modules; "robot" the ESGM simulator (IIOP over TLS on the robot's address) and
 * the BehaviourMonitoringModuleESGM; "planner" reads the repository; "intruder" has no certificate
 * of the deployment. Every JVM is started with ModuleManager (or the command) in its namespace. The
 * lifting session flows from robot to learner and ends in affordances the planner reads; the
 * intruder without a certificate, with one of another CA, with an expired one and with plain RMI
 * can neither list the registry nor read, add or stop, each refusal logged by the server, nothing
 * stored; a hostile object from the authenticated planner is rejected by the filter; a config with
 * a network host and no key store fails at start naming the parameter; openssl's s_client sees TLS
 * 1.3 and a certificate request and gets no RMI service without a certificate (and does with one).
 *
 * <p>Needs root and iproute2 (CI runs as root); skipped with the reason elsewhere.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class MultiHostTlsIT {

    private static final String OUTCOMES = "10110010";
    private static final String[] PIPELINE = {
        "PartitioningModule.xml", "PartitioningControlModuleCounterBased.xml",
        "RelevantSensorChannelExtractionModule.xml", "RelevantSensorChannelExtractionModuleCue.xml",
        "RelevantSensorChannelExtractionControlModuleBasic.xml", "EventCharacterisationModule.xml",
        "EventCharacteriserControlModulePrototype.xml", "AffordanceRepresentationRepository.xml",
        "DataSupplyControl.xml"};

    @TempDir
    static Path dir;
    private NetworkNamespaces net;
    private DeploymentCertificates certs;
    private DeploymentCertificates otherCa;
    private String learner;
    private String robot;
    private String planner;
    private String intruder;
    private int registryPort;
    private int esgmPort;
    private List<String> rmiPort;
    private JavaProcess registry;
    private JavaProcess asm;
    private JavaProcess monitor;
    private JavaProcess simulator;
    private final List<JavaProcess> learners = new ArrayList<>();
    private Path stub;

    @BeforeAll
    void hosts() throws Exception {
        String why = NetworkNamespaces.unavailable();
        ExternalTools.require(why == null, "network namespaces (" + why + "; they need root)", "iproute2");
        net = new NetworkNamespaces("learner", "robot", "planner", "intruder");
        learner = net.host("learner").address();
        robot = net.host("robot").address();
        planner = net.host("planner").address();
        intruder = net.host("intruder").address();
        registryPort = 20_000 + ThreadLocalRandom.current().nextInt(10_000); // each namespace has its own ports
        esgmPort = registryPort + 1;
        rmiPort = List.of("-Dmacs.rmi.registryPort=" + registryPort, "-XX:+UseSerialGC");

        Workspace.create(dir);
        certs = new DeploymentCertificates(dir.resolve("certs/multihost"));
        certs.createCa("multihost", DeploymentCertificates.CA_DAYS, false);
        certs.createHost("learner", List.of(learner), DeploymentCertificates.HOST_DAYS, null, false);
        certs.createHost("robot", List.of(robot), DeploymentCertificates.HOST_DAYS, null, false);
        certs.createHost("planner", List.of(planner), DeploymentCertificates.HOST_DAYS, null, false);
        certs.createHost("expired", List.of(intruder), 1, "-10d", false);
        otherCa = new DeploymentCertificates(dir.resolve("certs/elsewhere"));
        otherCa.createCa("elsewhere", DeploymentCertificates.CA_DAYS, false);
        otherCa.createHost("intruder", List.of(intruder), DeploymentCertificates.HOST_DAYS, null, false);

        registry = net.java("learner", "registry", dir, rmiPort, ModuleManager.class.getName(), "--registry",
                learner + ":" + registryPort, "--tls", certs.hostFolder("learner").toString());
        registry.awaitLine(l -> l.startsWith("registry running at " + learner + ":" + registryPort + " over TLS 1.3"),
                90_000);
        asm = startLearnerModule("ApplicationSpacesModuleEmpty.xml");
        for (String c : PIPELINE) {
            learners.add(net.java("learner", c, dir, rmiPort, ModuleManager.class.getName(),
                    learnerConfig(c).toString()));
        }
        for (JavaProcess p : learners) {
            p.awaitLine(l -> l.startsWith("bound //" + learner + ":" + registryPort + "/") && l.contains("over TLS 1.3"),
                    180_000);
        }
        monitor = net.java("robot", "monitor", dir, rmiPort, ModuleManager.class.getName(), monitorConfig().toString());
        monitor.awaitLine(l -> l.startsWith("bound //" + robot + ":" + registryPort + "/BehaviourMonitoringModule")
                && l.contains("over TLS 1.3"), 120_000);
        simulator = net.java("robot", "EsgmSimulator", dir, List.of(), EsgmSimulator.class.getName(), "--host", robot,
                "--port", Integer.toString(esgmPort), "--speed", "0", "--outcomes", OUTCOMES, "--seed", "11", "--tls",
                certs.hostFolder("robot").toString());
        simulator.awaitLine(l -> l.equals("corbaloc:ssliop:1.2@" + robot + ":" + esgmPort + "/ESGM"), 90_000);
    }

    @AfterAll
    void cleanUp() {
        if (net != null) {
            net.close();
        }
    }

    /** The TLS parameters of host {@code host}'s folder. */
    private String tls(String host) {
        Path f = certs.hostFolder(host);
        return "    <Parameter name=\"TlsKeyStore\">" + f.resolve(DeploymentCertificates.KEY_STORE) + "</Parameter>\n"
                + "    <Parameter name=\"TlsTrustStore\">" + f.resolve(DeploymentCertificates.TRUST_STORE) + "</Parameter>\n"
                + "    <Parameter name=\"TlsPasswordFile\">" + f.resolve(DeploymentCertificates.PASSWORD) + "</Parameter>\n"
                + "    <Parameter name=\"TlsDeniedSerials\">" + f.resolve(DeploymentCertificates.DENIED_SERIALS)
                + "</Parameter>\n";
    }

    /** The project's config file {@code name} moved to the learner (its address for 127.0.0.1) with its TLS. */
    private Path learnerConfig(String name) throws IOException {
        Path f = Workspace.config(dir, name);
        String text = Files.readString(f).replace("127.0.0.1", learner).replace("  </Parameters>", tls("learner")
                + "  </Parameters>");
        Path out = f.resolveSibling("multihost-" + name);
        Files.writeString(out, text);
        return out;
    }

    private JavaProcess startLearnerModule(String name) throws Exception {
        JavaProcess p = net.java("learner", name, dir, rmiPort, ModuleManager.class.getName(), learnerConfig(name).toString());
        p.awaitLine(l -> l.startsWith("bound //" + learner + ":" + registryPort + "/") && l.contains("over TLS 1.3"),
                120_000);
        return p;
    }

    /** The monitor on the robot: the robot's ESGM over TLS, the learner's ApplicationSpacesModule. */
    private Path monitorConfig() throws IOException {
        Path f = Workspace.config(dir, "BehaviourMonitoringModuleESGM.xml");
        String text = Files.readString(f)
                .replace("<RegistryHost>127.0.0.1</RegistryHost>", "<RegistryHost>" + robot + "</RegistryHost>")
                .replace("corbaloc::127.0.0.1:20570/ESGM", "corbaloc:ssliop:" + robot + ":" + esgmPort + "/ESGM")
                .replace("//127.0.0.1/ApplicationSpacesModule", "//" + learner + "/ApplicationSpacesModule")
                .replaceAll("(<Parameter name=\"MaximumReconnectDelay\">)\\d+", "$1500")
                .replace("  </Parameters>", tls("robot") + "  </Parameters>");
        assertFalse(text.contains("127.0.0.1"), text);
        Path out = f.resolveSibling("multihost-monitor.xml");
        Files.writeString(out, text);
        return out;
    }

    /** Runs TlsProbe as a member on {@code host}; returns its line for the command. */
    private String member(String host, String... command) throws Exception {
        List<String> args = new ArrayList<>(List.of("member", certs.hostFolder(host).toString(), learner + ":" + registryPort));
        args.addAll(List.of(command));
        try (JavaProcess p = net.java(host, "probe " + command[0], dir, rmiPort, TlsProbe.class.getName(),
                args.toArray(String[]::new))) {
            assertEquals(0, p.awaitExit(400_000), p.output());
            return p.output().lines().filter(l -> l.startsWith(command[0] + ":")).findFirst()
                    .orElseThrow(() -> new AssertionError(p.output()));
        }
    }

    /** Runs TlsProbe as the intruder; returns its output. */
    private String intrude(String key, String transport) throws Exception {
        try (JavaProcess p = net.java("intruder", "intruder " + key, dir, rmiPort, TlsProbe.class.getName(), "intruder",
                key, certs.hostFolder("planner").toString(), transport, learner + ":" + registryPort, stub.toString(),
                LiftingSession.BEHAVIOUR)) {
            assertEquals(0, p.awaitExit(120_000), p.output());
            return p.output();
        }
    }

    /** What a run showed, for the test's output (the evidence a reader of the log looks for). */
    private static void show(String what, String text) {
        System.out.println("MultiHostTlsIT: " + what + ":\n  " + String.join("\n  ", text.lines().toList()));
    }

    private static void assertAllRefused(String output) {
        show("intruder", output);
        for (String op : List.of("list", "read", "add", "stop")) {
            assertTrue(output.lines().anyMatch(l -> l.startsWith(op + ": REFUSED")), op + " must be refused:\n" + output);
        }
    }

    private static void awaitLog(JavaProcess p, String text) throws InterruptedException {
        p.awaitLine(l -> l.contains(text), 30_000);
    }

    private static long count(JavaProcess p, String text) {
        return p.output().lines().filter(l -> l.contains(text)).count();
    }

    /** Waits until {@code p} logged {@code text} more often than {@code before} times. */
    private static void awaitMore(JavaProcess p, String text, long before) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (count(p, text) <= before) {
            if (System.nanoTime() > end) {
                throw new AssertionError(p.name + " did not log '" + text + "' again:\n" + p.output());
            }
            Thread.sleep(100);
        }
    }

    @Test
    @Order(1)
    @Timeout(900)
    void theLiftingSessionFlowsFromRobotToLearnerAndEndsInAffordancesThePlannerReads() throws Exception {
        assertEquals("await-count: OK " + OUTCOMES.length(), member("planner", "await-count", "ApplicationSpacesModule",
                LiftingSession.BEHAVIOUR, Integer.toString(OUTCOMES.length()), "240"), monitor.output());
        String found = member("planner", "await-behaviour", "AffordanceRepresentationRepository", LiftingSession.BEHAVIOUR,
                "300");
        assertTrue(found.matches("await-behaviour: OK [1-9]\\d*"), found + "\n" + learners.get(learners.size() - 1).output());
        // the planner's own command, over TLS with the planner's folder
        String url = "//" + learner + ":" + registryPort + "/AffordanceRepresentationRepository";
        try (JavaProcess q = net.java("planner", "AffordanceQuery", dir, List.of(), AffordanceQuery.class.getName(),
                "--tls", certs.hostFolder("planner").toString(), "--url", url, "list", LiftingSession.BEHAVIOUR)) {
            assertEquals(0, q.awaitExit(120_000), q.output());
            assertTrue(q.output().lines().anyMatch(l -> l.contains("\t" + LiftingSession.BEHAVIOUR + "\t")), q.output());
        }
        // and across hosts over IIOP with TLS too: the planner reads the robot's ESGM
        try (JavaProcess e = net.java("planner", "EsgmProbe", dir, List.of(), EsgmProbe.class.getName(),
                certs.hostFolder("planner").toString(), "corbaloc:ssliop:" + robot + ":" + esgmPort + "/ESGM")) {
            assertEquals(0, e.awaitExit(120_000), e.output());
            assertTrue(e.output().contains("streams: OK"), e.output());
        }
    }

    @Test
    @Order(2)
    @Timeout(600)
    void theIntruderIsRefusedEveryWayAndEachRefusalIsLogged() throws Exception {
        stub = dir.resolve("asm.stub");
        assertTrue(member("planner", "save-stub", "ApplicationSpacesModule", stub.toString()).startsWith("save-stub: OK"));
        String from = "TLS refused a connection from /" + intruder + ":";

        assertAllRefused(intrude("none", "tls"));
        awaitLog(registry, from);
        awaitLog(asm, "no client certificate");
        assertAllRefused(intrude(otherCa.hostFolder("intruder").toString(), "tls"));
        awaitLog(asm, "the certificate is not one of the deployment's CA");
        assertAllRefused(intrude(certs.hostFolder("expired").toString(), "tls"));
        awaitLog(asm, "the certificate expired");
        assertAllRefused(intrude("none", "plain"));
        awaitLog(asm, "not TLS: plain RMI");
        assertTrue(asm.output().lines().filter(l -> l.contains(from)).count() >= 4, asm.output());
        show("the ApplicationSpacesModule on the learner logged", String.join("\n", asm.output().lines()
                .filter(l -> l.contains(from)).toList()));
        show("the registry on the learner logged", String.join("\n", registry.output().lines()
                .filter(l -> l.contains(from)).toList()));

        // nothing the intruder sent is stored
        assertEquals("count: OK " + OUTCOMES.length(), member("planner", "count", "ApplicationSpacesModule",
                LiftingSession.BEHAVIOUR));
        assertFalse(member("planner", "ids", "ApplicationSpacesModule", LiftingSession.BEHAVIOUR).contains("intruded"));
        try (var walk = Files.walk(dir.resolve("var"))) {
            assertFalse(walk.anyMatch(p -> p.getFileName().toString().contains("intruded")), "an intruder's set on disk");
        }
        assertTrue(asm.isAlive(), "stopModule did not stop it");
    }

    @Test
    @Order(3)
    @Timeout(300)
    void aHostileObjectFromTheAuthenticatedPlannerIsStillRejectedByTheFilter() throws Exception {
        Path marker = dir.resolve("hostile-marker");
        String line = member("planner", "hostile", "ApplicationSpacesModule", LiftingSession.BEHAVIOUR, marker.toString());
        assertTrue(line.startsWith("hostile: REFUSED") && line.contains("REJECTED"), line);
        assertFalse(Files.exists(marker), "the payload was instantiated on the learner");
        assertEquals("count: OK " + OUTCOMES.length(), member("planner", "count", "ApplicationSpacesModule",
                LiftingSession.BEHAVIOUR));
    }

    @Test
    @Order(4)
    @Timeout(300)
    void aNetworkConfigWithoutKeyStoreFailsAtStartNamingTheParameter() throws Exception {
        Path f = dir.resolve("config/no-tls.xml");
        Files.writeString(f, String.join("\n", "<?xml version=\"1.0\"?>", "<LAModule>",
                "  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>",
                "  <RegistryHost>" + learner + "</RegistryHost>", "  <ID>Plain</ID>", "  <Parameters>",
                "    <Parameter name=\"ID\">plain</Parameter>", "  </Parameters>", "</LAModule>", ""));
        try (JavaProcess p = net.java("learner", "no-tls", dir, rmiPort, ModuleManager.class.getName(), f.toString())) {
            assertEquals(ModuleManager.CONFIG_ERROR, p.awaitExit(120_000), p.output());
            assertTrue(p.output().contains(f + " line 4: RegistryHost " + learner + " is not a loopback address"), p.output());
            assertTrue(p.output().contains("parameter TlsKeyStore is missing"), p.output());
            assertFalse(p.output().contains("bound //"), p.output());
        }
    }

    /** Runs openssl s_client in {@code host} against {@code address:port}, sending the start of a JRMP connection. */
    private String sClient(String host, String address, int port, String... extra) throws Exception {
        List<String> cmd = new ArrayList<>(net.in(host));
        cmd.addAll(List.of("timeout", "30", "openssl", "s_client", "-connect", address + ":" + port, "-tls1_3", "-msg",
                "-ign_eof"));
        cmd.addAll(List.of(extra));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        // JRMP: magic "JRMI", version 2, stream protocol; a server that serves answers with ProtocolAck
        // 0x4e, then the client's host as it sees it
        p.getOutputStream().write(new byte[] {'J', 'R', 'M', 'I', 0, 2, 0x4b});
        p.getOutputStream().close();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.ISO_8859_1);
        p.waitFor(40, TimeUnit.SECONDS);
        return out;
    }

    private int asmPort() throws Exception {
        String line = member("planner", "save-stub", "ApplicationSpacesModule", dir.resolve("port.stub").toString());
        Matcher m = Pattern.compile(Pattern.quote(learner) + ":(\\d+)").matcher(line);
        assertTrue(m.find(), line);
        return Integer.parseInt(m.group(1));
    }

    @Test
    @Order(5)
    @Timeout(300)
    void opensslSeesTls13AndACertificateRequestAndGetsNoRmiWithoutACertificate() throws Exception {
        ExternalTools.require(ExternalTools.onPath("openssl") != null, "openssl", "openssl");
        int port = asmPort();
        String refused = "TLS refused a connection from /" + intruder;
        long asmBefore = count(asm, refused);
        long simBefore = count(simulator, refused);
        String without = sClient("intruder", learner, port);
        assertTrue(without.contains("TLSv1.3"), without);
        assertTrue(without.contains("CertificateRequest"), without);
        assertFalse(without.contains(intruder), "a JRMP ProtocolAck naming the client came back:\n" + without);
        show("openssl s_client without a certificate", String.join("\n", without.lines().filter(l -> l.contains("TLSv1.3")
                || l.contains("CertificateRequest") || l.contains("Alert") || l.contains("alert")).toList()));
        awaitMore(asm, refused, asmBefore);
        // the same with the planner's certificate (as PEM) is served: the ack names the planner
        Path pem = dir.resolve("planner.pem");
        NetworkNamespaces.run("openssl", "pkcs12", "-in", certs.hostFolder("planner").resolve(DeploymentCertificates.KEY_STORE)
                .toString(), "-nodes", "-passin", "file:" + certs.hostFolder("planner").resolve(DeploymentCertificates.PASSWORD),
                "-out", pem.toString());
        String with = sClient("planner", learner, port, "-cert", pem.toString(), "-key", pem.toString());
        assertTrue(with.contains("TLSv1.3") && with.contains("CertificateRequest"), with);
        assertTrue(with.contains(planner), "served: the ProtocolAck names the planner:\n" + with);
        // the ESGM's port likewise asks for a certificate and serves nothing without one
        String esgm = sClient("intruder", robot, esgmPort);
        assertTrue(esgm.contains("TLSv1.3") && esgm.contains("CertificateRequest"), esgm);
        awaitMore(simulator, refused, simBefore);
    }

    /**
     * Issue 28, item 2: about 100 idle TCP connections per port from a host without a certificate
     * made a member's add fail and the modules' logs grow 1.1 MB a minute. Now a stranger holds at
     * most a few handshake slots per port: with 200 idle connections to the registry's and the
     * ApplicationSpacesModule's port (reopened as they are closed), a member lists, adds and
     * counts as usual, and each log grows by a few lines.
     */
    @Test
    @Order(6)
    @Timeout(400)
    void idleConnectionsOfAStrangerDoNotStarveTheMembers() throws Exception {
        int port = asmPort();
        long t0 = System.nanoTime();
        assertTrue(member("planner", "list").startsWith("list: OK"));
        double usual = (System.nanoTime() - t0) / 1e9;
        String refused = "TLS refused a connection from /" + intruder;
        long asmLines = count(asm, refused);
        long registryLines = count(registry, refused);
        int asmBytes = asm.output().length();
        int registryBytes = registry.output().length();
        try (JavaProcess idle = net.java("intruder", "IdleConnections", dir, List.of(), IdleConnections.class.getName(),
                learner, "200", "25", Integer.toString(registryPort), Integer.toString(port))) {
            idle.awaitLine(l -> l.startsWith("holding "), 60_000);
            long a = System.nanoTime();
            String list = member("planner", "list");
            String add = member("planner", "add", "ApplicationSpacesModule", "idle-test", "during-idle");
            String count = member("planner", "count", "ApplicationSpacesModule", "idle-test");
            double took = (System.nanoTime() - a) / 1e9;
            assertTrue(list.startsWith("list: OK") && list.contains("ApplicationSpacesModule"), list);
            assertTrue(add.startsWith("add: OK"), add);
            assertEquals("count: OK 1", count);
            assertTrue(took < 3 * usual + 30, "three member commands took " + took + " s during the attack, one "
                    + usual + " s before");
            assertEquals(0, idle.awaitExit(120_000), idle.output());
            show("the stranger", idle.output().strip() + "; the member's list, add and count took " + String.format("%.1f", took)
                    + " s (one list before: " + String.format("%.1f", usual) + " s)");
        }
        long asmMore = count(asm, refused) - asmLines;
        long registryMore = count(registry, refused) - registryLines;
        int asmGrew = asm.output().length() - asmBytes;
        int registryGrew = registry.output().length() - registryBytes;
        show("refusal lines logged during the 25 s", "ApplicationSpacesModule " + asmMore + " lines, " + asmGrew
                + " bytes; registry " + registryMore + " lines, " + registryGrew + " bytes");
        assertTrue(asmMore >= 1 && registryMore >= 1, "the refusals are not logged");
        // one line per peer and kind of refusal every 10 s: a 25 s attack costs a few dozen lines at most, not thousands
        assertTrue(asmMore <= 20 && registryMore <= 20, asmMore + " / " + registryMore + " lines");
        assertTrue(asmGrew < 32_000 && registryGrew < 32_000, asmGrew + " / " + registryGrew + " bytes");
    }
}
