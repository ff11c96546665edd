package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;
import macs.ofai.learning.modules.management.ModuleManager;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.BehaviourMonitoringModule;

/**
 * The README's demo as separate processes: the ESGM simulator command, the ApplicationSpacesModule
 * and the BehaviourMonitoringModuleESGM each under its own ModuleManager; the test only watches
 * over RMI, then partitions what arrived.
 */
class SeparateProcessesTest {

    private static String config(String type, String id, String... parameters) {
        StringBuilder b = new StringBuilder("<?xml version=\"1.0\"?>\n<LAModule>\n  <Type>" + type
                + "</Type>\n  <RegistryHost>127.0.0.1</RegistryHost>\n  <ID>" + id + "</ID>\n  <Parameters>\n");
        for (int i = 0; i < parameters.length; i += 2) {
            b.append("    <Parameter name=\"").append(parameters[i]).append("\">").append(parameters[i + 1])
                    .append("</Parameter>\n");
        }
        return b.append("  </Parameters>\n</LAModule>\n").toString();
    }

    @Test
    @Timeout(240)
    void simulatorModulesAndMonitoringInThreeProcesses(@TempDir Path dir) throws Exception {
        int registryPort = EsgmSimulator.freePort("127.0.0.1");
        int esgmPort = EsgmSimulator.freePort("127.0.0.1");
        String outcomes = "10110010";
        List<String> rmiPort = List.of("-D" + RmiEndpoints.PORT_PROPERTY + "=" + registryPort);
        Path asmConfig = dir.resolve("asm.xml");
        Files.writeString(asmConfig, config("macs.ofai.learning.modules.ApplicationSpacesModule", "ApplicationSpacesModule",
                "ID", "demo-esgm", "ModuleLocationWriter", "store", "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT"));
        Path bmmConfig = dir.resolve("bmm.xml");
        Files.writeString(bmmConfig, config("macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM",
                "BehaviourMonitoringModule", "ESGM", "corbaloc::127.0.0.1:" + esgmPort + "/ESGM",
                "ApplicationSpacesModuleInterface", "//127.0.0.1/ApplicationSpacesModule",
                "PreApplicationLength", "200", "PostApplicationLength", "300", "PullInterval", "20",
                "MaximumReconnectDelay", "500"));
        SimulationScript script;
        try (JavaProcess asm = new JavaProcess("ApplicationSpacesModule", dir, rmiPort, ModuleManager.class.getName(),
                asmConfig.toString());
                JavaProcess bmm = new JavaProcess("BehaviourMonitoringModule", dir, rmiPort,
                        ModuleManager.class.getName(), bmmConfig.toString())) {
            RmiEndpoints.RegistryAddress registry = new RmiEndpoints.RegistryAddress("127.0.0.1", registryPort);
            ApplicationSpacesModuleInterface store = await(registry, "ApplicationSpacesModule",
                    ApplicationSpacesModuleInterface.class, asm);
            BehaviourMonitoringModule monitor = await(registry, "BehaviourMonitoringModule",
                    BehaviourMonitoringModule.class, bmm);
            // The ESGM comes last: the monitoring module waits for it with back-off.
            Path scriptFile = dir.resolve("script.txt");
            try (JavaProcess sim = new JavaProcess("EsgmSimulator", dir, List.of(), EsgmSimulator.class.getName(),
                    "--port", Integer.toString(esgmPort), "--speed", "4", "--outcomes", outcomes, "--seed", "11",
                    "--write-script", scriptFile.toString())) {
                sim.awaitLine(l -> l.startsWith("corbaloc::127.0.0.1:" + esgmPort + "/ESGM"), 30_000);
                script = SimulationScript.read(scriptFile);
                long deadline = System.currentTimeMillis() + 90_000;
                while (store.getNumberOfTrajectorySets(LiftingSession.BEHAVIOUR) < outcomes.length()
                        && System.currentTimeMillis() < deadline) {
                    Thread.sleep(100);
                }
                assertEquals(0, sim.awaitExit(30_000), "the simulator ends with its script:\n" + sim.output());
            }
            assertEquals(outcomes.length(), store.getNumberOfTrajectorySets(LiftingSession.BEHAVIOUR), bmm.output());
            assertEquals(outcomes.length(), monitor.getNumberOfInvocations());
            ApplicationSpace space = store.getApplicationSpace(LiftingSession.BEHAVIOUR);
            SessionAssertions.assertRecorded(script, space, 200, 300);
            SessionAssertions.assertPartitionsRecoverOutcomes(script, space);
            for (JavaProcess p : List.of(bmm, asm)) {
                p.pressEnter();
                assertEquals(0, p.awaitExit(20_000), p.name + " stops on ENTER:\n" + p.output());
            }
        }
        assertTrue(Files.isDirectory(dir.resolve("store")), "the ApplicationSpacesModule persisted");
        // The demo's last step: the partitioning command on what was persisted (spec 5.4).
        Path out = Files.createDirectories(dir.resolve("partitioning"));
        java.io.ByteArrayOutputStream log = new java.io.ByteArrayOutputStream();
        java.io.PrintStream ps = new java.io.PrintStream(log, true, java.nio.charset.StandardCharsets.UTF_8);
        int status = macs.ofai.learning.partitioning.PartitioningJob.run(new String[] {"--output", out.toString(),
            "--no-png", dir.resolve("store").toString(), LiftingSession.BEHAVIOUR}, ps, ps);
        assertEquals(0, status, log.toString(java.nio.charset.StandardCharsets.UTF_8));
        java.util.Map<String, java.util.Set<String>> outcomesByPartition = new java.util.HashMap<>();
        java.util.Map<String, java.util.Set<String>> partitionsByOutcome = new java.util.HashMap<>();
        java.util.Map<String, String> outcomeOf = new java.util.HashMap<>();
        script.applications().forEach(a -> outcomeOf.put(ApplicationRecorder.setID(a.begin()), a.outcome()));
        List<String> lines = Files.readAllLines(out.resolve("SetPartitions.txt"));
        assertEquals(outcomes.length(), lines.size(), String.join("\n", lines));
        for (String line : lines) {
            String[] f = line.split("\t");
            String outcome = outcomeOf.get(f[0]);
            assertTrue(outcome != null && !f[1].equals("-1"), line);
            outcomesByPartition.computeIfAbsent(f[1], k -> new java.util.HashSet<>()).add(outcome);
            partitionsByOutcome.computeIfAbsent(outcome, k -> new java.util.HashSet<>()).add(f[1]);
        }
        outcomesByPartition.values().forEach(v -> assertEquals(1, v.size(), "SetPartitions.txt: " + lines));
        partitionsByOutcome.values().forEach(v -> assertEquals(1, v.size(), "SetPartitions.txt: " + lines));
    }

    @Test
    @Timeout(180)
    void anEsgmProcessKilledMidStreamAndStartedAgainCostsNothing(@TempDir Path dir) throws Exception {
        int esgmPort = EsgmSimulator.freePort("127.0.0.1");
        String outcomes = "1001";
        SimulationScript script = new LiftingSession().seed(11).script(LiftingSession.parseOutcomes(outcomes));
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"))) {
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(macs.ofai.tools.ParameterProvider.of(
                    MonitoringPipelineTest.parameters("corbaloc::127.0.0.1:" + esgmPort + "/ESGM", rmi.url()),
                    "BehaviourMonitoringModule"));
            try {
                try (JavaProcess sim = new JavaProcess("EsgmSimulator", dir, List.of(), EsgmSimulator.class.getName(),
                        "--port", Integer.toString(esgmPort), "--speed", "2", "--outcomes", outcomes, "--seed", "11")) {
                    sim.awaitLine(l -> l.startsWith("corbaloc::"), 30_000);
                    MonitoringPipelineTest.awaitStored(m, 1, 60_000);
                    sim.kill(); // mid-stream: the second application is recorded or about to be
                }
                Thread.sleep(1000);
                assertTrue(m.getWarnings().stream().anyMatch(w -> w.contains("corbaloc::127.0.0.1:" + esgmPort)),
                        m.getWarnings().toString());
                // Started again, it serves the same script; the module resumes at its positions.
                try (JavaProcess sim = new JavaProcess("EsgmSimulator again", dir, List.of(),
                        EsgmSimulator.class.getName(), "--port", Integer.toString(esgmPort), "--speed", "0",
                        "--outcomes", outcomes, "--seed", "11")) {
                    sim.awaitLine(l -> l.startsWith("corbaloc::"), 30_000);
                    MonitoringPipelineTest.awaitStored(m, outcomes.length(), 60_000);
                }
            } finally {
                m.stopModule();
            }
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR), MonitoringPipelineTest.PRE,
                    MonitoringPipelineTest.POST);
        }
    }

    private static <T extends java.rmi.Remote> T await(RmiEndpoints.RegistryAddress registry, String id, Class<T> type,
            JavaProcess p) throws Exception {
        long deadline = System.currentTimeMillis() + 60_000;
        while (true) {
            try {
                return new RmiEndpoints.ModuleURL(registry, id).lookup(type);
            } catch (java.rmi.RemoteException | java.rmi.NotBoundException e) {
                if (!p.isAlive() || System.currentTimeMillis() > deadline) {
                    throw new IllegalStateException(id + " did not appear: " + e + "\n" + p.output(), e);
                }
                Thread.sleep(200);
            }
        }
    }
}
