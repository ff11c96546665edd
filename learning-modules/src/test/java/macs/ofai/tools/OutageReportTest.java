package macs.ofai.tools;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;

import org.junit.jupiter.api.Test;
import org.slf4j.LoggerFactory;

/** An outage is said once, then at growing intervals, then once more when it ends. */
class OutageReportTest {

    @Test
    void aPollerFailingEverySecondForAnHourLogsAHandfulOfLines() {
        AtomicLong now = new AtomicLong(1_000_000);
        OutageReport r = new OutageReport(LoggerFactory.getLogger(OutageReportTest.class), "ESGM x", now::get);
        List<Long> logged = new ArrayList<>();
        for (int s = 0; s < 3600; s++) {
            if (r.failed("connection refused")) {
                logged.add(now.get() - 1_000_000);
            }
            now.addAndGet(1000);
        }
        // at 0 s, then 30 s later, then 60, 120, 240, 480, 960 s after the previous one (growing)
        assertEquals(List.of(0L, 30_000L, 90_000L, 210_000L, 450_000L, 930_000L, 1_890_000L), logged);
        assertTrue(r.isOut());
        assertTrue(r.recovered(), "the end of the outage is said");
        assertFalse(r.recovered(), "once");
        assertFalse(r.isOut());
        assertTrue(r.failed("again"), "a new outage is said at once");
    }

    @Test
    void repeatsAreCappedAtHalfAnHour() {
        AtomicLong now = new AtomicLong();
        OutageReport r = new OutageReport(LoggerFactory.getLogger(OutageReportTest.class), "peer", now::get);
        long last = 0;
        long gap = 0;
        for (int s = 0; s < 6 * 3600; s++) {
            if (r.failed("down")) {
                gap = now.get() - last;
                last = now.get();
            }
            now.addAndGet(1000);
        }
        assertEquals(OutageReport.LONGEST_REPEAT_MILLIS, gap);
    }
}
