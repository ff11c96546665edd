package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ThreadLocalRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.modules.it.Workspace;
import macs.ofai.learning.modules.management.Architecture;
import macs.ofai.learning.modules.management.DeploymentCertificates;
import macs.ofai.tools.Json;

/**
 * One deployment file across hosts (network namespaces joined by a bridge), each host running its
 * part with {@code architecture up <deployment> --host NAME} over TLS: "learner" the registry, the
 * ApplicationSpacesModule and the learning modules; "robot" the ESGM simulator (a Program of the
 * deployment) and the monitor. From "planner", {@code architecture status --until lift --tls}
 * waits until the lifting session has become affordances, and reports them. SIGTERM to each
 * {@code up} stops its host's part.
 */
class ArchitectureAcrossHostsTest {

    static final String[] LEARNING = {
        "ApplicationSpacesModuleEmpty.xml", "PartitioningModule.xml", "RelevantSensorChannelExtractionModule.xml",
        "RelevantSensorChannelExtractionModuleCue.xml", "EventCharacterisationModule.xml",
        "AffordanceRepresentationRepository.xml", "PartitioningControlModuleCounterBased.xml",
        "RelevantSensorChannelExtractionControlModuleBasic.xml", "EventCharacteriserControlModulePrototype.xml",
        "DataSupplyControl.xml"};

    static String tls(Path f) {
        return "    <Parameter name=\"TlsKeyStore\">" + f.resolve(DeploymentCertificates.KEY_STORE) + "</Parameter>\n"
                + "    <Parameter name=\"TlsTrustStore\">" + f.resolve(DeploymentCertificates.TRUST_STORE) + "</Parameter>\n"
                + "    <Parameter name=\"TlsPasswordFile\">" + f.resolve(DeploymentCertificates.PASSWORD) + "</Parameter>\n"
                + "    <Parameter name=\"TlsDeniedSerials\">" + f.resolve(DeploymentCertificates.DENIED_SERIALS)
                + "</Parameter>\n";
    }

    @Test
    @Timeout(900)
    @SuppressWarnings("unchecked")
    void eachHostRunsItsPartAndThePlannerSeesTheAffordances(@TempDir Path dir) throws Exception {
        String why = NetworkNamespaces.unavailable();
        ExternalTools.require(why == null, "network namespaces (" + why + "; they need root)", "iproute2");
        try (NetworkNamespaces net = new NetworkNamespaces("learner", "robot", "planner")) {
            String learner = net.host("learner").address();
            String robot = net.host("robot").address();
            String planner = net.host("planner").address();
            int port = 20_000 + ThreadLocalRandom.current().nextInt(10_000);
            int esgmPort = port + 1;
            Workspace.create(dir);
            DeploymentCertificates certs = new DeploymentCertificates(dir.resolve("certs"));
            certs.createCa("lab", DeploymentCertificates.CA_DAYS, false);
            for (String[] h : new String[][] {{"learner", learner}, {"robot", robot}, {"planner", planner}}) {
                certs.createHost(h[0], List.of(h[1]), DeploymentCertificates.HOST_DAYS, null, false);
            }
            Path configs = Files.createDirectories(dir.resolve("config/lab"));
            StringBuilder d = new StringBuilder("<?xml version=\"1.0\"?>\n<Deployment name=\"lab\" logs=\"../../var/log\""
                    + " registry=\"127.0.0.1:" + port + "\">\n"
                    + "  <Host name=\"learner\" address=\"" + learner + "\"/>\n"
                    + "  <Host name=\"robot\" address=\"" + robot + "\"/>\n");
            for (String c : LEARNING) {
                String text = Files.readString(Workspace.config(dir, c)).replace("127.0.0.1", learner)
                        .replace("../var/", "../../var/")
                        .replace("  </Parameters>", tls(certs.hostFolder("learner")) + "  </Parameters>");
                Files.writeString(configs.resolve(c), text);
                d.append("  <Module config=\"../lab/").append(c).append("\" host=\"learner\"/>\n");
            }
            String monitor = Files.readString(Workspace.config(dir, "BehaviourMonitoringModuleESGM.xml"))
                    .replace("<RegistryHost>127.0.0.1</RegistryHost>", "<RegistryHost>" + robot + "</RegistryHost>")
                    .replace("corbaloc::127.0.0.1:20570/ESGM", "corbaloc:ssliop:" + robot + ":" + esgmPort + "/ESGM")
                    .replace("//127.0.0.1/ApplicationSpacesModule", "//" + learner + "/ApplicationSpacesModule")
                    .replace("  </Parameters>", tls(certs.hostFolder("robot")) + "  </Parameters>");
            Files.writeString(configs.resolve("BehaviourMonitoringModuleESGM.xml"), monitor);
            d.append("  <Program id=\"EsgmSimulator\" main=\"").append(EsgmSimulator.class.getName())
                    .append("\" host=\"robot\" ready=\"port:").append(esgmPort).append("\">\n");
            for (String a : List.of("--host", robot, "--port", Integer.toString(esgmPort), "--speed", "0", "--loop",
                    "--outcomes", "10110010", "--seed", "11", "--tls", certs.hostFolder("robot").toString())) {
                d.append("    <Arg>").append(a).append("</Arg>\n");
            }
            d.append("  </Program>\n  <Module config=\"../lab/BehaviourMonitoringModuleESGM.xml\" host=\"robot\""
                    + " after=\"EsgmSimulator\"/>\n</Deployment>\n");
            Path deployment = Files.createDirectories(dir.resolve("config/deployments")).resolve("lab.xml");
            Files.writeString(deployment, d.toString());

            List<String> opts = List.of("-Dmacs.rmi.registryPort=" + port,
                    "-Dmacs.child.jvmOptions=-Xmx256m,-XX:TieredStopAtLevel=1,-XX:+UseSerialGC");
            JavaProcess upLearner = net.java("learner", "up", dir, opts, Architecture.class.getName(), "up",
                    deployment.toString(), "--host", "learner", "--tls", certs.hostFolder("learner").toString());
            upLearner.awaitLine(l -> l.contains("deployment lab is up"), 400_000);
            assertTrue(upLearner.output().contains("up  registry (registry at " + learner + ":" + port + ","),
                    upLearner.output());
            JavaProcess upRobot = net.java("robot", "up", dir, opts, Architecture.class.getName(), "up",
                    deployment.toString(), "--host", "robot", "--tls", certs.hostFolder("robot").toString());
            upRobot.awaitLine(l -> l.contains("deployment lab is up"), 300_000);

            JavaProcess status = net.java("planner", "status", dir, opts, Architecture.class.getName(), "status",
                    deployment.toString(), "--until", LiftingSession.BEHAVIOUR, "--timeout", "400", "--json", "--tls",
                    certs.hostFolder("planner").toString());
            assertEquals(0, status.awaitExit(450_000), status.output() + "\n----- learner\n" + upLearner.output());
            String out = status.output();
            Map<String, Object> report = (Map<String, Object>) Json.parse(out.substring(out.indexOf('{')));
            List<Object> modules = (List<Object>) report.get("modules");
            List<String> up = new ArrayList<>();
            for (Object o : modules) {
                Map<String, Object> m = (Map<String, Object>) o;
                if ("up".equals(m.get("state"))) {
                    up.add((String) m.get("id"));
                }
            }
            assertTrue(up.containsAll(List.of("ApplicationSpacesModule", "GraphPartitioner", "BehaviourMonitoringModule",
                    "AffordanceRepresentationRepository")), "up across both hosts, asked from the planner: " + up);
            List<Object> repos = (List<Object>) report.get("repositories");
            Map<String, Object> repo = (Map<String, Object>) repos.get(0);
            assertTrue(repo.get("behaviours").toString().contains(LiftingSession.BEHAVIOUR), repo.toString());

            upRobot.close();
            upLearner.close();
        }
    }
}
