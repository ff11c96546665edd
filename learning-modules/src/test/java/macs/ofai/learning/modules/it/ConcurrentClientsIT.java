package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;

/**
 * Several clients adding at once lose nothing; a client killed in the middle of a call (its large
 * TrajectorySet half sent) harms nobody: nothing of it is stored and the others go on.
 */
class ConcurrentClientsIT {

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @AfterEach
    void stop() {
        if (procs != null) {
            procs.close();
        }
    }

    @Test
    void concurrentAddsAndAClientDyingMidCall() throws Exception {
        Workspace.create(dir);
        procs = new ModuleProcesses(dir.resolve("logs"));
        procs.startRegistry();
        ModuleProcesses.Launched asm = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        String url = "//127.0.0.1:" + procs.port() + "/ApplicationSpacesModule";
        ApplicationSpacesModuleInterface module = RmiEndpoints.ModuleURL.parse(url).lookup(ApplicationSpacesModuleInterface.class);

        ModuleProcesses.Launched rude = procs.launch("rude-client", RudeClient.class.getName(), url, "shared");
        ModuleProcesses.awaitOutput(rude, "MIDCALL", Duration.ofSeconds(60));

        Map<String, TrajectorySet> sent = new ConcurrentHashMap<>();
        ExecutorService pool = Executors.newFixedThreadPool(6);
        List<Future<?>> work = new ArrayList<>();
        for (int c = 0; c < 6; c++) {
            int client = c;
            work.add(pool.submit(() -> {
                // each client has its own stub, as separate programs would
                ApplicationSpacesModuleInterface own = RmiEndpoints.ModuleURL.parse(url).lookup(ApplicationSpacesModuleInterface.class);
                for (int i = 0; i < 20; i++) {
                    String space = i % 2 == 0 ? "shared" : "client " + client;
                    TrajectorySet s = TestSets.of("c" + client + "-" + i, 2, 30);
                    own.addTrajectorySet(space, s);
                    sent.put(space + "\u0000" + s.getID(), s);
                    if (client == 0 && i == 5) {
                        rude.kill(); // dies with its call half on the wire, while the others add
                    }
                }
                return null;
            }));
        }
        for (Future<?> f : work) {
            f.get(120, TimeUnit.SECONDS);
        }
        pool.shutdown();
        assertTrue(!rude.process().isAlive());
        assertTrue(!rude.output().contains("DONE"), "the rude client was to be killed mid-call: " + rude.output());

        for (var e : sent.entrySet()) {
            String space = e.getKey().substring(0, e.getKey().indexOf('\u0000'));
            assertEquals(e.getValue(), module.getTrajectorySet(space, e.getValue().getID()), e.getKey());
        }
        assertEquals(60, module.getNumberOfTrajectorySets("shared"), "60 shared sets, none of the rude client's");
        assertNull(module.getTrajectorySet("shared", "rude"));
        for (int c = 0; c < 6; c++) {
            assertEquals(10, module.getNumberOfTrajectorySets("client " + c));
        }
        asm.enter();
        assertEquals(0, asm.waitFor(Duration.ofSeconds(60)), asm.output());
        var stored = new ApplicationSpacesModuleFileReader().read(dir.resolve("var/applicationSpacesModules/learned"));
        ApplicationSpace shared = stored.getApplicationSpace("shared");
        assertEquals(60, shared.size());
        assertEquals(7, stored.getApplicationSpaceIDs().size());
    }
}
