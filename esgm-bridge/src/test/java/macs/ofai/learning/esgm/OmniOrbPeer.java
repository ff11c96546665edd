package macs.ofai.learning.esgm;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.SimulationScript;

/**
 * The C++ ESGM stand-in (src/test/cpp/esgm_peer.cc) against omniORB: built by {@link #build()}
 * from the project's idl/ (standardised by {@link IdlStandardiser}) with omniidl and g++ into
 * target/omniorb, and run as a separate process on loopback.
 */
final class OmniOrbPeer implements AutoCloseable {

    static final Path DIR = Path.of("target", "omniorb");
    static final Path BINARY = DIR.resolve("esgm_peer");
    private static final Path SOURCE = Path.of("src", "test", "cpp", "esgm_peer.cc");

    /** Checks the tools (fail under CI, skip otherwise) and builds the peer unless it is up to date. */
    static synchronized Path build() throws Exception {
        ExternalTools.require(ExternalTools.onPath("omniidl") != null, "omniidl", "omniidl");
        ExternalTools.require(ExternalTools.onPath("g++") != null, "g++", "g++");
        ExternalTools.require(Files.exists(Path.of("/usr/include/omniORB4/CORBA.h")), "omniORB headers",
                "libomniorb4-dev");
        Path idl = Path.of(System.getProperty("macs.root", ".."), "idl");
        Path idlCopy = DIR.resolve("idl");
        Path gen = DIR.resolve("gen");
        FileTime newest = Files.getLastModifiedTime(SOURCE);
        try (var files = Files.list(idl)) {
            for (Path p : (Iterable<Path>) files::iterator) {
                FileTime t = Files.getLastModifiedTime(p);
                newest = t.compareTo(newest) > 0 ? t : newest;
            }
        }
        if (Files.exists(BINARY) && Files.getLastModifiedTime(BINARY).compareTo(newest) > 0) {
            return BINARY;
        }
        IdlStandardiser.standardiseDirectory(idl, idlCopy);
        Files.createDirectories(gen);
        // omniidl's C++ back end takes one file at a time.
        for (String f : List.of("value.idl", "esgm.idl")) {
            run(gen, "omniidl", "-bcxx", "-Wbh=.hh", "-Wbs=SK.cc", "-I" + idlCopy.toAbsolutePath(),
                    idlCopy.resolve(f).toAbsolutePath().toString());
        }
        run(gen, "g++", "-O1", "-std=c++17", "-I.", "-o", BINARY.toAbsolutePath().toString(),
                SOURCE.toAbsolutePath().toString(), "esgmSK.cc", "valueSK.cc", "-lomniORB4", "-lomnithread");
        return BINARY;
    }

    private static void run(Path dir, String... command) throws Exception {
        Process p = new ProcessBuilder(command).directory(dir.toFile()).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(300, TimeUnit.SECONDS) || p.exitValue() != 0) {
            p.destroyForcibly();
            throw new IllegalStateException(String.join(" ", command) + " failed:\n" + out);
        }
    }

    private final Process process;
    final int port;
    private final List<String> output = new ArrayList<>();

    /** Starts the peer serving {@code script} on a free loopback port; waits for it to be ready. */
    OmniOrbPeer(SimulationScript script) throws Exception {
        Path binary = build();
        Path file = Files.createTempFile(DIR, "script", ".txt");
        script.write(file);
        port = EsgmSimulator.freePort("127.0.0.1");
        process = new ProcessBuilder(binary.toAbsolutePath().toString(), file.toAbsolutePath().toString(),
                "-ORBendPoint", "giop:tcp:127.0.0.1:" + port).redirectErrorStream(true).start();
        BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
        CompletableFuture<Boolean> ready = CompletableFuture.supplyAsync(() -> {
            try {
                String line;
                while ((line = r.readLine()) != null) {
                    synchronized (output) {
                        output.add(line);
                    }
                    if (line.equals("READY")) {
                        return true;
                    }
                }
            } catch (IOException e) {
                // process gone
            }
            return false;
        });
        boolean ok;
        try {
            ok = ready.get(30, TimeUnit.SECONDS);
        } catch (Exception e) {
            ok = false;
        }
        if (!ok) {
            close();
            throw new IllegalStateException("esgm_peer did not start: " + output);
        }
        // Drain what else it prints, so that it never blocks on a full pipe.
        Thread drain = new Thread(() -> {
            try {
                while (r.readLine() != null) {
                    // discard
                }
            } catch (IOException ignored) {
                // gone
            }
        }, "esgm_peer output");
        drain.setDaemon(true);
        drain.start();
    }

    String corbaloc() {
        return "corbaloc::127.0.0.1:" + port + "/ESGM";
    }

    boolean isAlive() {
        return process.isAlive();
    }

    @Override
    public void close() {
        process.destroy();
        try {
            if (!process.waitFor(5, TimeUnit.SECONDS)) {
                process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
    }
}
